"""The interpreter: binds machines to the biped and steps batches of simulations in MuJoCo."""
