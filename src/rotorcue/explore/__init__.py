"""The OMCT explorer: its logic (:mod:`.state`, no browser needed) and the Panel app (:mod:`.app`)."""
