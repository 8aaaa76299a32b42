"""Gain tuning, bound conditions, Monte-Carlo sweeps and gains files for dobjax."""
