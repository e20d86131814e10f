# Helpers of the fastlaw rules (fastlaw.smk): the table layouts, their check, the jobs
# of the full table rebuild.

FASTLAW_PROBLEMS = ("normal", "tangential")


def fastlaw_table_cfg(problem):
    """The config of one table (fastlaw.tables.<problem>), keys sorted."""
    return section("fastlaw")["tables"][problem]


def fastlaw_check_layout():
    """Each table has one more edge than pieces; the slice names pieces that exist."""
    for problem in FASTLAW_PROBLEMS:
        table = fastlaw_table_cfg(problem)
        pieces = len(table["pieces"])
        if len(table["edges"]) != pieces + 1:
            sys.exit(f"bindercontact: invalid configuration:\n  fastlaw.tables.{problem}.edges has "
                     f"{len(table['edges'])} values (allowed: one more than its {pieces} pieces)")
        bad = [i for i in config["fastlaw"]["slice"][problem] if i >= pieces]
        if bad:
            sys.exit(f"bindercontact: invalid configuration:\n  fastlaw.slice.{problem} = {bad} is not "
                     f"allowed (allowed: piece indices below {pieces})")


fastlaw_check_layout()


def fastlaw_piece_cfg(problem, index):
    """Piece `index` of a table: its two edges, its node counts, the solver resolution."""
    table, i = fastlaw_table_cfg(problem), int(index)
    return {"problem": problem, "index": i, "edges": table["edges"][i:i + 2], "nodes": table["pieces"][i],
            "resolution": table["resolution"]}


def fastlaw_pieces(problem, indices=None):
    """The piece files of a table (every piece, or those listed)."""
    if indices is None:
        indices = range(len(config["fastlaw"]["tables"][problem]["pieces"]))
    return [f"{FASTLAW_TABLES}/pieces/{problem}_{i}.nc" for i in indices]


def fastlaw_sets(problem):
    """The validation sets of a table: name -> points (random boxes; the corners at the edges)."""
    validation = fastlaw_table_cfg(problem)["validation"]
    corners = validation["corners"] | {"edges": fastlaw_table_cfg(problem)["edges"]}
    return validation["boxes"] | {"corners": corners}


def fastlaw_set_size(spec):
    return spec["n"] if "n" in spec else len(spec["edges"]) * len(spec["d"]) * len(spec["nu1"])


def fastlaw_references(problem):
    """The reference chunk files of a table's validation design, set by set."""
    size = fastlaw_table_cfg(problem)["validation"]["chunk_points"]
    return [f"{FASTLAW_TABLES}/reference/{problem}_{name}_{c}.nc"
            for name, spec in fastlaw_sets(problem).items()
            for c in range(-(-fastlaw_set_size(spec) // size))]


def fastlaw_reference_cfg(problem, name, chunk):
    validation = fastlaw_table_cfg(problem)["validation"]
    return {"problem": problem, "name": name, "chunk": int(chunk), "chunk_points": validation["chunk_points"],
            "points": fastlaw_sets(problem)[name], "reference": validation["reference"]}


def fastlaw_samples_cfg(problem):
    return {"problem": problem} | section("fastlaw")["corrected"][problem]
