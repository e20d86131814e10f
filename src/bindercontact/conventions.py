"""The symbols and conventions of the paper's formulas and of this package, stated once.

Plain text and no dependencies: ``bindercontact normal --help`` and
``bindercontact tangential --help`` print the entries they need, the replication
report prints all of them, and the library's docstrings refer here.
"""

#: The two loads every model family solves: approach (normal) and sliding (tangential).
PROBLEMS = ("normal", "tangential")

#: (symbol, meaning) pairs, in the order the report shows them.
CONVENTIONS = [
    ("units", "any consistent set; with SI inputs (Pa, m) compliances are in m/N and stiffnesses in N/m."),
    ("h(r)", "binder thickness h0 (1 + d r^2/a^2), eq. (1), 0 <= d < 1, between one particle and the "
     "mid-plane z = 0 (h0 is half the gap on the axis); a is the radius of the bonded area."),
    ("E1 (particle)", "Young's modulus. It enters through Boussinesq's solution (6), whose factor "
     "(1 - nu1^2)/(pi E1) is exact only for Young's modulus; the paper's 'constraint modulus' "
     "(eq. 3) would be wrong here."),
    ("E2 (binder)", "constrained (oedometric) modulus 2 G2 (1 - nu2)/(1 - 2 nu2) of eq. (3), not its "
     "Young's modulus: the thin layer of (5) is in uniaxial strain."),
    ("G1, G2", "shear moduli (Cerruti/Mindlin for the particle, simple shear for the layer, eq. (11))."),
    ("delta", "displacement of one particle's centroid relative to the mid-plane z = 0 (eq. 4); the "
     "centre-to-centre approach is 2 delta."),
    ("C", "compliance delta/P (normal) or delta_x/P_x (tangential), in length/force."),
    ("DEM spring", "k = 1/(2 C) = P/(2 delta) is the stiffness of a spring between the particle centres, "
     "C the compliance reported here (normal or tangential)."),
    ("C_ref", "eq. (47), (1/a)(1/E1 + 1/E2), used only to normalise Fig. 4."),
]

