// A sim header for the bypasses to reach.
