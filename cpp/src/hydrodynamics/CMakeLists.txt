# Sources of the hydrodynamics area.
