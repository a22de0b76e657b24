"""sph_sweep: runs a grid of solver configurations as recorded sph_launch runs."""
