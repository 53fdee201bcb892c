# GoogleTest suite of the hydrodynamics area.
