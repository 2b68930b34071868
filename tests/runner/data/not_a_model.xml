This is not MJCF.
