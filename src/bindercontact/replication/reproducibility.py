r"""How far a recomputation may differ from a stored result on another machine.

numpy's bundled OpenBLAS picks its kernels by CPU and splits its work by thread count,
so a dense or banded solve rounds differently from one machine to the next, and an
ill-conditioned solve carries the difference up by its condition number. Every check
that compares a recomputation with stored package data (the tests marked
``regeneration``, the claims ``layer-table-*``, ``envelope-*`` and
``fastlaw-table-reproducible``) holds it to a tolerance from this module: the largest
difference measured between the package data and their recomputation with
``OPENBLAS_CORETYPE=Prescott`` and ``=Sandybridge`` and with two threads, times
:data:`SAFETY`, rounded up. Each tolerance is far below the error bounds the library
states for the same quantity (1e-4 and more for the layer tables and the envelope,
1e-12 for the interpolated law's F).

Measured spreads against the package data, built with the native kernel (Haswell) of an
AMD EPYC with one thread; tolerance = :data:`SAFETY` x spread, rounded up:

* layer tables, q at a node: spread 4.8e-11 over all 28 800 + 18 900 nodes (Prescott);
  tolerance 5e-10;
* layer tables, a Chebyshev coefficient of q: 1.0e-12 (the same); 1e-11;
* layer tables, the layer bound at a node: 2.9e-10 (the same); 3e-9;
* envelopes, a value (absolute): 5.7e-11 over all nodes of both (Prescott); 6e-10;
* fast-law tables, a coefficient of F: 3.4e-16 over pieces 9 and 16 (normal) and 16
  (tangential), Prescott and Sandybridge; 1e-14.

On 40 random nodes per table, Sandybridge and two threads stay within the Prescott
spreads (q 1.2e-11, layer bound 2.6e-11, envelope 2.0e-12). The largest spreads lie at
thick, nearly incompressible, soft binders (h0/a = 0.23, nu2 = 0.45, E1/M2 = 50-100),
where the layer model's stiffness is worst conditioned. The layer bound moves more than q
because it is a difference of two solves, |C(4 modes) - C(2 modes)|/C.

Bit-for-bit equality is asked only where the computation is the same on every machine by
construction: a NetCDF round trip, integer layouts and settings, coefficients rounded to
their stated digits.
"""

from __future__ import annotations

#: Tolerance over the largest measured spread.
SAFETY = 10.0
#: |q_rebuilt - q_package| at a node of a layer table (q = ln(C_layer/C_reduced)).
LAYER_TABLE_Q = 5e-10
#: |c_rebuilt - c_package| of a layer table's Chebyshev coefficient of q.
LAYER_TABLE_COEFFICIENT = 1e-11
#: |b_rebuilt - b_package| of the layer bound at a node of a layer table.
LAYER_TABLE_BOUND = 3e-9
#: |v_rebuilt - v_package| of an envelope value (itself a relative error, so absolute).
ENVELOPE_VALUE = 6e-10
#: |c_rebuilt - c_package| of a fast-law table's coefficient of F (an error in F is a relative error of C).
FASTLAW_COEFFICIENT = 1e-14
