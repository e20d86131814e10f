# Default workflow profile, applied to every local run.
# A job killed mid-write leaves no output under its final name (outputs are written
# to a temporary name and renamed), so rerunning incomplete jobs is always safe.
rerun-incomplete: true
