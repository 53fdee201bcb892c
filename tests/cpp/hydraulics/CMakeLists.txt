# GoogleTest suite of the hydraulics area.
