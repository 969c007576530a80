"""Helpers for tests of badatp and of code that uses it: synthetic ADS-B from a prediction (adsb)."""
