"""Studies: the paper's experiments (`paper`), Cramér-Rao layout maps (`layout_maps`), design (`design`)."""
