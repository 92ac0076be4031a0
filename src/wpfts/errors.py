"""The error raised for bad user input: a message that names the input and says what is wrong."""


class InputError(ValueError):
    """Bad input from a user (config value, profile file, command-line argument).

    The message always names the offending input (a config key, a file path, an argument) so that the
    user can find and fix it without reading a traceback.
    """


class StepTooLarge(InputError):
    """A run's fixed integration step too large for the creep forces of its wheelsets (the check before a run,
    ``Simulation._check_step``): a caller that chooses the step itself (the wear loop) may take a finer one."""
