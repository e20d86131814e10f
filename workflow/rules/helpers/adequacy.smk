# Helpers of the adequacy rules (adequacy.smk).

def map_chunk_cfg(index):
    """One chunk of the larger FEM map: one value of h0/a."""
    cfg = section("adequacy.map") | {"nu1": config["scene"]["nu1"]}
    return cfg | {"h0_over_a": [cfg["h0_over_a"][int(index)]]}
