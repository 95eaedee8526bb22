from enum import IntEnum


class ExitStatus(IntEnum):
    OK = 0
    CHECK_FAILED = 1
    BAD_INPUT = 2
    SIMULATION_FAILED = 3
    INTERRUPTED = 130
