"""sph_plot: PNG and SVG figures of sphlcm runs and sweeps.

matplotlib from Debian (python3-matplotlib): well kept, packaged, and with
the Agg backend it writes PNG and SVG without a display."""
