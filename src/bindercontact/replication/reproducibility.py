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

* layer tables, q at a node: spread 4.0e-11 over all 28 800 + 18 900 nodes (a full
  rebuild under Prescott); tolerance 5e-10;
* layer tables, a Chebyshev coefficient of q: 1.1e-12 (the same); 2e-11;
* layer tables, the layer bound at a node: 1.3e-10 (the same); 2e-9;
* envelopes, a value (absolute): 5.5e-11 over all nodes of both (Prescott); 6e-10;
* fast-law tables, a coefficient of F: 3.4e-16 over pieces 9 and 16 (normal) and 16
  (tangential), Prescott and Sandybridge; 1e-14.

On 40 random nodes per table, Sandybridge and two threads stay within the Prescott
spreads (q 1.2e-11, layer bound 2.6e-11, envelope 1.8e-12). The largest spreads lie at
thick, nearly incompressible, soft binders (h0/a = 0.23, nu2 = 0.45, E1/M2 = 50-100),
where the layer model's stiffness is worst conditioned (5e9 against 3e7-1.5e8 at
ordinary nodes). The layer bound moves more than q because it is a difference of two
solves, |C(4 modes) - C(2 modes)|/C.

An archive (``bindercontact verify``) is compared with a rebuild that may run on another
machine, so its numbers are held to the spread of the whole build: ``|a - b| <= rtol |b| +
atol``, with ``atol`` for dimensionless numbers only (units ``1``, and every claim's
measured numbers, which are ratios and relative errors). Measured between two builds of
the tiny test config, native against ``OPENBLAS_CORETYPE=Prescott`` (no verdict changed;
134 NetCDF variables and 55 claim numbers differed beyond a plain relative 1e-9):

* dimensional results outside the DEM stage: at most 4.8e-9 relative (the bridges' ks);
  every other within 1e-9;
* dimensionless numbers outside the DEM stage: at most 5.3e-11 absolute beyond 1e-9
  relative (relative errors and estimates at the level of the solvers' rounding);
* the DEM stage (YADE relaxes each packing until its unbalanced force falls below a
  threshold, so a rounding difference in a spring moves where it stops): the stiffness
  matrix 2.0e-5 relative, the moduli 9.8e-7, the unbalanced-force ratio 1.3e-5
  absolute, the bridges' layer-model estimate 3.1e-9 absolute; a run's step count by one
  of YADE's stopping checks (100 steps of 3 400, the tiny scene's z loading, with the
  springs 8e-10 apart): the step counts carry ``reproducible_atol`` of two checks;
* claims' measured numbers outside the DEM stage: ratios of two numbers that both carry
  rounding (error/bound) up to 3.9e-9 absolute; ``fastlaw-interpolated-bound``, the
  interpolated law's error (itself at rounding, 1e-15) over its bound, 2.8e-2: its
  ledger entry carries ``reproducible_atol``;
* slopes fitted to errors at the level of rounding (observed convergence orders, the
  decades gained per level, the smallest slope of p r at extreme stiffness ratios): up to 2.2e-5 absolute;
  their variables carry ``reproducible_atol``.

Bit-for-bit equality is asked only where the computation is the same on every machine by
construction: a NetCDF round trip, integer layouts and settings, coefficients rounded to
their stated digits.
"""

from __future__ import annotations

from typing import NamedTuple

#: Tolerance over the largest measured spread.
SAFETY = 10.0
#: |q_rebuilt - q_package| at a node of a layer table (q = ln(C_layer/C_reduced)).
LAYER_TABLE_Q = 5e-10
#: |c_rebuilt - c_package| of a layer table's Chebyshev coefficient of q.
LAYER_TABLE_COEFFICIENT = 2e-11
#: |b_rebuilt - b_package| of the layer bound at a node of a layer table.
LAYER_TABLE_BOUND = 2e-9
#: |v_rebuilt - v_package| of an envelope value (itself a relative error, so absolute).
ENVELOPE_VALUE = 6e-10
#: |c_rebuilt - c_package| of a fast-law table's coefficient of F (an error in F is a relative error of C).
FASTLAW_COEFFICIENT = 1e-14


class Tolerance(NamedTuple):
    """|a - b| <= rtol |b| + atol; atol applies to dimensionless numbers only."""

    rtol: float
    atol: float


#: An archive's numbers outside the stages of :data:`ARCHIVE_BY_STAGE` (spreads 4.8e-9
#: relative and 5.3e-11 absolute, times 10, rounded up).
ARCHIVE = Tolerance(rtol=1e-9, atol=1e-9)
#: A claim's measured numbers (ratios such as error/bound of two numbers that both carry
#: rounding: spread 3.9e-9 absolute, times 10, rounded up); a claim whose numbers sit at
#: the level of rounding states its own ``reproducible_atol`` in the ledger.
ARCHIVE_CLAIMS = Tolerance(rtol=1e-9, atol=5e-8)
#: Stages whose results depend on where an iteration stops (spreads 2.0e-5 relative,
#: 1.3e-5 absolute, times 10).
ARCHIVE_BY_STAGE = {"dem": Tolerance(rtol=2e-4, atol=2e-4)}
#: ``reproducible_atol`` of a slope fitted to errors at the level of rounding (spread 2.2e-5, times 10).
FITTED_SLOPE = 2e-4
