# GoogleTest suite of the mooring area.
