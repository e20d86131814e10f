"""One package per stage of the replication, named by topic: its builders, judges and figures."""
