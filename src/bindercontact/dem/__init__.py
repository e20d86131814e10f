"""What a discrete element model does with the law.

* :mod:`.network`: the exact static equilibrium of a periodic bonded sphere packing,
  its relaxed 6x6 stiffness (:func:`~bindercontact.dem.network.effective_stiffness`);
* :mod:`.yade`: the bond springs set on a YADE scene's interactions.

The springs themselves are :func:`bindercontact.bond_springs`; the bridge geometry
:func:`bindercontact.bridge`.
"""
