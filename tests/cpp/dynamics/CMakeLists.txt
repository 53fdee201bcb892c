# GoogleTest suite of the dynamics area.
