"""rotorcue: objective motion-cueing analysis of helicopter flight simulation.

Layers (data flows one way): ``rotorcue.heli`` (helicopter model) ->
``rotorcue.cueing`` (washout MCA, hexapod) -> ``rotorcue.omct`` -> plots/report.
"""

__version__ = "0.1.0"
