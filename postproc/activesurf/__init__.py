"""Post-processing for activesurf output (h5py, numpy, matplotlib)."""
