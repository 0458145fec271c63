"""fsmtool: author biped gaits as data (finite-state machines of key poses) and run them in MuJoCo."""

__version__ = "0.1.0"
