"""The compare stage: accuracy against cost across the stages (its figure only; the
numbers are the normal, tangential and fastlaw stages' cost datasets)."""
