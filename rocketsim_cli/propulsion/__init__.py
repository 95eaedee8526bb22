"""Motors: file readers, designation codes, the motor's mass over time, and the library."""
