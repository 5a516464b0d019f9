"""Mission task elements: the tasks, their courses, controllers, turbulence, scoring and spectra."""

#: Every task (each a course, :mod:`.courses`); which of them a model flies is its flight's
#: (:func:`rotorcue.mte.flight.flight_of`): the 6-DOF Lynx all four, the 3-DOF Lynx the first two.
TASKS = ("hover", "takeoff-abort", "lateral-reposition", "pirouette")
