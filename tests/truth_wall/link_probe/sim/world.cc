int SimulatedWorld() { return 1; }
