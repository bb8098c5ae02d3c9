// Replaced by the monitor sources.
