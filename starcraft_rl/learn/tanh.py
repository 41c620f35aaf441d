"""tanh of a whole hidden layer at once, bit for bit the C library's ``tanh``.

``math.tanh`` in compiled code is a call into the C library, about 10 ns each; a decision needs
50 per candidate, an SGD step 100. This module computes 8 at a time in vector registers with the
very same IEEE operations as the library the published runs were made with (glibc 2.36 on
x86-64): fdlibm's ``tanh`` (sysdeps/ieee754/dbl-64/s_tanh.c) around ``expm1`` as glibc builds it
for CPUs with FMA (s_expm1.c compiled with -mfma, so some of its multiply-adds are fused; the
fused ones below were read off that build's machine code). Every branch of the scalar code
becomes a lane-wise select, every fused multiply-add an ``llvm.fma`` (exactly rounded once on any
CPU), so the result does not depend on the machine or its C library. Over tens of millions of
inputs spread across every exponent and every branch boundary it equals glibc's ``tanh`` on every
bit (tests/test_learn.py checks a sample, and golden values that hold on any platform).

The arguments that tanh passes to expm1 lie in [-2, -2^-54] (|x| < 1) or [2, 44) (1 <= |x| < 22),
so only expm1's branches for those are needed: k = 0, k = -1, k <= -2, 2 <= k <= 19, 20 <= k <=
56 and k > 56 (k is the power of two split off by the argument reduction).
"""

from __future__ import annotations

import math

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic

from starcraft_rl.sim.jit import inline_kernel

LANES = 8
_F = ir.DoubleType()
_VF = ir.VectorType(_F, LANES)
_VI = ir.VectorType(ir.IntType(64), LANES)

# fdlibm's constants (as glibc 2.36 stores them)
_INVLN2 = 1.4426950408889634  # 1 / ln 2
_LN2_HI = 0.6931471803691238
_LN2_LO = 1.9082149292705877e-10
_Q1, _Q2, _Q3 = -0.03333333333333313, 0.0015873015872548146, -7.93650757867488e-05
_Q4, _Q5 = 4.008217827329362e-06, -2.0109921818362437e-07


def _emit_tanh(b: ir.IRBuilder, x):
    """IR for tanh of the <8 x double> ``x``, operation for operation glibc's."""
    fma_fn = cgutils.get_or_insert_function(b.module, ir.FunctionType(_VF, [_VF] * 3), f"llvm.fma.v{LANES}f64")

    def cf(v):
        return ir.Constant(_VF, [v] * LANES)

    def ci(v):
        return ir.Constant(_VI, [v] * LANES)

    def fma(p, q, r):  # p * q + r, rounded once
        return b.call(fma_fn, [p, q, r])

    def lt(p, q):
        return b.icmp_signed("<", p, q)

    def gt(p, q):
        return b.icmp_signed(">", p, q)

    def high_word(v):  # |high 32 bits| of a double, as fdlibm's GET_HIGH_WORD & 0x7fffffff
        return b.and_(b.ashr(b.bitcast(v, _VI), ci(32)), ci(0x7FFFFFFF))

    def scale(v, k52):  # v * 2^k by adding k to the exponent (fdlibm's SET_HIGH_WORD(y, hi + (k << 20)))
        return b.bitcast(b.add(b.bitcast(v, _VI), k52), _VF)

    xb = b.bitcast(x, _VI)
    ix = high_word(x)
    ax = b.bitcast(b.and_(xb, ci(0x7FFFFFFFFFFFFFFF)), _VF)
    # tanh: |x| < 1 -> t = expm1(-2|x|), z = -t / (t + 2); else t = expm1(2|x|), z = 1 - 2 / (t + 2)
    small = b.icmp_signed("<=", ix, ci(0x3FEFFFFF))
    a = b.select(small, b.fmul(ax, cf(-2.0)), b.fadd(ax, ax))
    # expm1(a): argument reduction a = k ln2 + r
    ha = high_word(a)
    general = gt(ha, ci(0x3FF0A2B1))  # |a| >= 1.5 ln2: k = (int)(a / ln2 +- 0.5)
    mid = gt(ha, ci(0x3FD62E42))  # |a| > 0.5 ln2 (with a < 0 here: k = -1)
    half = b.select(b.fcmp_ordered("<", a, cf(0.0)), cf(-0.5), cf(0.5))
    kg = b.fptosi(b.fadd(half, b.fmul(a, cf(_INVLN2))), _VI)  # truncates, as cvttsd2si
    k = b.select(general, kg, b.select(mid, ci(-1), ci(0)))
    t = b.sitofp(k, _VF)
    hi = b.select(general, fma(b.fneg(t), cf(_LN2_HI), a), b.fadd(a, cf(_LN2_HI)))
    lo = b.select(general, b.fmul(t, cf(_LN2_LO)), cf(-_LN2_LO))
    xr_red = b.fsub(hi, lo)
    c = b.fsub(b.fsub(hi, xr_red), lo)
    xr = b.select(mid, xr_red, a)
    # the rational approximation on the reduced argument
    hfx = b.fmul(xr, cf(0.5))
    hxs = b.fmul(xr, hfx)
    r2 = fma(hxs, cf(_Q3), cf(_Q2))
    r3 = fma(hxs, cf(_Q5), cf(_Q4))
    h2 = b.fmul(hxs, hxs)
    r1 = fma(hxs, cf(_Q1), cf(1.0))
    h4 = b.fmul(h2, h2)
    r1 = fma(h4, r3, fma(h2, r2, r1))
    tt = fma(b.fneg(r1), hfx, cf(3.0))
    e = b.fmul(b.fdiv(b.fsub(r1, tt), fma(b.fneg(xr), tt, cf(6.0))), hxs)
    # the result for each k
    em1_k0 = b.fsub(xr, fma(e, xr, b.fneg(hxs)))
    e = b.fsub(fma(b.fsub(e, c), xr, b.fneg(c)), hxs)
    em1_km1 = fma(cf(0.5), b.fsub(xr, e), cf(-0.5))
    k52 = b.shl(k, ci(52))
    em1_far = b.fsub(scale(b.fsub(cf(1.0), b.fsub(e, xr)), k52), cf(1.0))  # k <= -2 or k > 56
    kc = b.select(lt(k, ci(0)), ci(0), b.select(gt(k, ci(63)), ci(63), k))  # shift counts in range
    one_minus = b.bitcast(b.shl(b.sub(ci(0x3FF00000), b.ashr(ci(0x200000), b.select(gt(kc, ci(31)), ci(31), kc))), ci(32)), _VF)
    em1_lo = scale(b.fsub(one_minus, b.fsub(e, xr)), k52)  # 2 <= k <= 19: t = 1 - 2^-k
    two_mk = b.bitcast(b.shl(b.sub(ci(0x3FF), kc), ci(52)), _VF)
    em1_hi = scale(b.fadd(b.fsub(xr, b.fadd(e, two_mk)), cf(1.0)), k52)  # 20 <= k <= 56: t = 2^-k
    em1 = b.select(b.icmp_signed("==", k, ci(-1)), em1_km1, em1_k0)
    em1 = b.select(b.or_(lt(k, ci(-1)), gt(k, ci(56))), em1_far, em1)
    em1 = b.select(b.and_(gt(k, ci(1)), lt(k, ci(20))), em1_lo, em1)
    em1 = b.select(b.and_(gt(k, ci(19)), lt(k, ci(57))), em1_hi, em1)
    # back to tanh (one division: the two cases divide different numerators by t + 2)
    q = b.fdiv(b.select(small, b.fneg(em1), cf(2.0)), b.fadd(em1, cf(2.0)))
    z = b.select(small, q, b.fsub(cf(1.0), q))
    z = b.select(gt(ix, ci(0x4035FFFF)), b.fsub(cf(1.0), cf(1e-300)), z)  # |x| >= 22: 1 - tiny
    z = b.select(lt(xb, ci(0)), b.fneg(z), z)
    z = b.select(b.icmp_signed("<=", ix, ci(0x3C7FFFFF)), b.fmul(b.fadd(cf(1.0), x), x), z)  # |x| < 2^-55
    z = b.select(gt(ix, ci(0x7FEFFFFF)), b.fadd(x, x), z)  # nan stays nan
    is_inf = b.icmp_signed("==", b.and_(xb, ci(0x7FFFFFFFFFFFFFFF)), ci(0x7FF0000000000000))
    return b.select(is_inf, b.select(lt(xb, ci(0)), cf(-1.0), cf(1.0)), z)


# float32 (algo.precision=float32): the rational approximation Eigen uses for float tanh
# (odd degree-13 numerator over even degree-6 denominator on x clamped to +-7.9053, x itself below
# 4e-4), within 6 float32 ulp of tanh everywhere (tests/test_learn.py); not glibc's tanhf.
_F32 = ir.FloatType()
_VF32 = ir.VectorType(_F32, 2 * LANES)
_ALPHA = (4.89352455891786e-03, 6.37261928875436e-04, 1.48572235717979e-05, 5.12229709037114e-08,
          -8.60467152213735e-11, 2.00018790482477e-13, -2.76076847742355e-16)
_BETA = (4.89352518554385e-03, 2.26843463243900e-03, 1.18534705686654e-04, 1.19825839466702e-06)


def _emit_tanh_f32(b: ir.IRBuilder, x):
    fma_fn = cgutils.get_or_insert_function(b.module, ir.FunctionType(_VF32, [_VF32] * 3), f"llvm.fma.v{2 * LANES}f32")

    def cf(v):
        return ir.Constant(_VF32, [v] * (2 * LANES))

    clamp = 7.90531110763549805
    xc = b.select(b.fcmp_ordered(">", x, cf(clamp)), cf(clamp), x)
    xc = b.select(b.fcmp_ordered("<", xc, cf(-clamp)), cf(-clamp), xc)
    x2 = b.fmul(xc, xc)
    p = b.call(fma_fn, [x2, cf(_ALPHA[6]), cf(_ALPHA[5])])
    for c in reversed(_ALPHA[:5]):
        p = b.call(fma_fn, [x2, p, cf(c)])
    p = b.fmul(xc, p)
    q = b.call(fma_fn, [x2, cf(_BETA[3]), cf(_BETA[2])])
    for c in reversed(_BETA[:2]):
        q = b.call(fma_fn, [x2, q, cf(c)])
    ax = b.bitcast(b.and_(b.bitcast(x, ir.VectorType(ir.IntType(32), 2 * LANES)),
                          ir.Constant(ir.VectorType(ir.IntType(32), 2 * LANES), [0x7FFFFFFF] * (2 * LANES))), _VF32)
    return b.select(b.fcmp_ordered("<", ax, cf(0.0004)), x, b.fdiv(p, q))


@intrinsic
def _tanh_block(typingctx, src, dst, j):
    """dst[j:j+L] = tanh(src[j:j+L]) (contiguous arrays; L = 8 float64 or 16 float32 lanes)."""
    sig = types.void(src, dst, j)

    def codegen(context, builder, signature, args):
        single = signature.args[0].dtype == types.float32
        vec = _VF32 if single else _VF
        sa = context.make_array(signature.args[0])(context, builder, args[0])
        da = context.make_array(signature.args[1])(context, builder, args[1])
        p = builder.bitcast(builder.gep(sa.data, [args[2]]), vec.as_pointer())
        x = builder.load(p, align=4)
        z = _emit_tanh_f32(builder, x) if single else _emit_tanh(builder, x)
        builder.store(z, builder.bitcast(builder.gep(da.data, [args[2]]), vec.as_pointer()), align=4)
        return context.get_dummy_value()

    return sig, codegen


@inline_kernel
def tanh_into(src, dst) -> None:
    """dst[j] = tanh(src[j]) for j < len(src) (float64: glibc's; float32: the approximation above);
    src and dst must be different arrays of one type (a last block that overlaps the one before it
    is computed from src again)."""
    n = src.shape[0]
    lanes = 64 // src.itemsize
    if (n < lanes or src.strides[0] != src.itemsize or dst.strides[0] != dst.itemsize
            or src.itemsize != dst.itemsize):
        for j in range(n):
            dst[j] = math.tanh(src[j])
        return
    j = 0
    while j + lanes <= n:
        _tanh_block(src, dst, j)
        j += lanes
    if j < n:
        _tanh_block(src, dst, n - lanes)
