"""Mission task elements: turbulence, controller, tasks, ADS-33 scoring, spectra."""
