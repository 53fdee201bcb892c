# Sources of the hydraulics area.
