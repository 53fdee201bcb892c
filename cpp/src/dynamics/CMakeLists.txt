# Sources of the dynamics area.
