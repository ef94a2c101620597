"""Figure drawing shared by the notebooks: style and CSV of exactly the plotted data
(:mod:`.plotting`), and the time-history figures 10-13, 14d, 15c (:mod:`.time_history`).
"""
