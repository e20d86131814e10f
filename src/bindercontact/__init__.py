"""bindercontact: compliance of two elastic particles bonded by a thin elastic binder.

An executable replication of Zhu, Chang & Rish (1996), "Normal and tangential
compliance for conforming binder contact I: elastic binder", Int. J. Solids Struct.,
and a contact law for discrete element models.
"""

__version__ = "0.1.0"
