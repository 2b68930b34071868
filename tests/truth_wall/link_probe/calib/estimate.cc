int Estimate() { return 0; }
