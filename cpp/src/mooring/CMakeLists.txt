# Sources of the mooring area.
