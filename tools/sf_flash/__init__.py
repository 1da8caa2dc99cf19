"""Flashing firmware onto a foot: the emulated targets' image files (and the openocd
command for a real foot). See ``tools/flash --help``."""
