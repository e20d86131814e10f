"""The ``bindercontact`` command: the parser and its commands (:mod:`.parser`), the text
reports of the joint laws (:mod:`.laws`), the grain law (:mod:`.grains`), the chosen law
(:mod:`.chosen`) and the batch springs of a CSV of bonds (:mod:`.springs`)."""

from bindercontact.cli.parser import main

__all__ = ["main"]
