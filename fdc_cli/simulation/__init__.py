"""Time simulation of the aircraft: scenarios, pilot inputs, the engine and its results."""
