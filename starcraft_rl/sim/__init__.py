"""The combat simulator: Brood War marine combat frame by frame, compiled with numba."""
