"""Motion cueing: classical washout (python-control and fast engine), hexapod, vestibular models."""
