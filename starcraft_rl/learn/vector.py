"""Register-blocked row kernels for the networks' sparse layers (and the dense input's non-zeros).

The hidden layer of a sparse input is ``h = b + sum_k w[idx_k] * val_k``, and its SGD step is
``w[idx_k] -= (lr * val_k) * delta``, over rows of H = 50 hidden units. Written as plain loops
(k outer, j inner) numba vectorises the inner loop but keeps ``h`` in memory, so every input row
loads, adds and stores all of ``h`` again (it cannot prove ``h`` and ``w`` apart). These kernels
emit the LLVM IR directly: the H accumulators (or H deltas) stay in vector registers of 64 bytes
(8 doubles or 16 floats: a zmm register with AVX-512, two ymm with AVX2) for the whole pass over
the inputs.

float64 (``algo.precision=float64``, the published runs') is exact: every lane does the same IEEE
operations in the same order as the scalar loop (``b[j]``, then ``+ w[idx_0, j] * val_0``,
``+ w[idx_1, j] * val_1``, ... one multiply then one add each, no fused multiply-add: the IR
carries no fast-math flags), so the results are the same bits. float32 arrays
(``algo.precision=float32``, the default) take fused multiply-adds instead (one rounding per step: not the
float64 numbers anyway). When H is not a multiple of the vector width, the accumulation's last
vector ends at H and overlaps the one before it; the overlapping lanes compute the same values
twice, so storing both is harmless. The update cannot overlap (a lane would be stepped twice): its
last lanes are stepped one by one in the same pass. Rows must be contiguous along H: the callers
check the strides and fall back to the scalar loops otherwise.
"""

from __future__ import annotations

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic

from starcraft_rl.sim.jit import inline_kernel

VECTOR_BYTES = 64
LANES = 8  # float64 lanes of a vector (the non-zero scan works on the float64 input)
_I64 = ir.IntType(64)
_I8P = ir.IntType(8).as_pointer()


class _Vec:
    """The LLVM types of a vector of ``dtype`` and how to multiply-add in it."""

    def __init__(self, dtype):
        self.fused = dtype == types.float32
        self.elem = ir.FloatType() if self.fused else ir.DoubleType()
        self.lanes = VECTOR_BYTES // (4 if self.fused else 8)
        self.vec = ir.VectorType(self.elem, self.lanes)
        self.zeros = ir.Constant(ir.VectorType(ir.IntType(32), self.lanes), [0] * self.lanes)

    def ptr(self, builder, base, offset):
        return builder.bitcast(builder.gep(base, [offset]), self.vec.as_pointer())

    def splat(self, builder, x):
        if x.type != self.elem:
            x = builder.fptrunc(x, self.elem)
        v = builder.insert_element(cgutils.get_null_value(self.vec), x, _I64(0))
        return builder.shuffle_vector(v, v, self.zeros)

    def mul_add(self, builder, a, b, acc):
        """acc + a * b: two roundings in float64 (exact to the scalar loop), one in float32."""
        if self.fused:
            fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(self.vec, [self.vec] * 3),
                                                f"llvm.fma.v{self.lanes}f32")
            return builder.call(fn, [a, b, acc])
        return builder.fadd(acc, builder.fmul(a, b))

    def mul_sub(self, builder, acc, a, b):
        """acc - a * b (float32: one rounding)."""
        if self.fused:
            return self.mul_add(builder, builder.fneg(a), b, acc)
        return builder.fsub(acc, builder.fmul(a, b))


def _row_base(builder, wa, net):
    """Byte address of w[net, 0, 0] and the byte stride of a row."""
    s0, s1, _ = cgutils.unpack_tuple(builder, wa.strides, 3)
    return builder.gep(builder.bitcast(wa.data, _I8P), [builder.mul(net, s0)]), s1


def _row(builder, wnet, s1, i, elem):
    return builder.bitcast(builder.gep(wnet, [builder.mul(i, s1)]), elem.as_pointer())


def _make_accumulate(nv: int):
    """out[j] = init[j] + sum_k w[net, idx[k], j] * val[k] (k = start..start+nnz-1 in order) for the
    lanes of nv vectors at j0, j0 + lanes, ..., j0 + lanes (nv - 2) and jlast."""

    @intrinsic
    def accumulate(typingctx, out, init, w, net, idx, val, start, nnz, j0, jlast):
        sig = types.void(out, init, w, net, idx, val, start, nnz, j0, jlast)

        def codegen(context, builder, signature, args):
            out_v, init_v, w_v, net_v, idx_v, val_v, start_v, nnz_v, j0_v, jl_v = args
            at = signature.args
            vt = _Vec(at[2].dtype)
            outa = context.make_array(at[0])(context, builder, out_v)
            inita = context.make_array(at[1])(context, builder, init_v)
            wa = context.make_array(at[2])(context, builder, w_v)
            idxa = context.make_array(at[4])(context, builder, idx_v)
            vala = context.make_array(at[5])(context, builder, val_v)
            offs = [builder.add(j0_v, _I64(vt.lanes * v)) for v in range(nv - 1)] + [jl_v]
            accs = []
            for off in offs:
                a = cgutils.alloca_once(builder, vt.vec)  # promoted to a register
                builder.store(builder.load(vt.ptr(builder, inita.data, off), align=4), a)
                accs.append(a)
            wnet, s1 = _row_base(builder, wa, net_v)
            with cgutils.for_range(builder, nnz_v) as loop:
                k = builder.add(start_v, loop.index)
                row = _row(builder, wnet, s1, builder.load(builder.gep(idxa.data, [k])), vt.elem)
                x = vt.splat(builder, builder.load(builder.gep(vala.data, [k])))
                for off, a in zip(offs, accs):
                    wv = builder.load(vt.ptr(builder, row, off), align=4)
                    builder.store(vt.mul_add(builder, wv, x, builder.load(a)), a)
            for off, a in zip(offs, accs):
                builder.store(builder.load(a), vt.ptr(builder, outa.data, off), align=4)
            return context.get_dummy_value()

        return sig, codegen

    return accumulate


def _make_step(nv: int):
    """w[net, idx[k], j] -= (lr * val[k]) * d[j] for the lanes of nv vectors at j0, j0 + lanes, ...
    and the ``tail`` lanes after them one by one (in the same pass over k)."""

    @intrinsic
    def step(typingctx, w, net, idx, val, start, nnz, lr, d, j0, tail):
        sig = types.void(w, net, idx, val, start, nnz, lr, d, j0, tail)

        def codegen(context, builder, signature, args):
            w_v, net_v, idx_v, val_v, start_v, nnz_v, lr_v, d_v, j0_v, tail_v = args
            at = signature.args
            vt = _Vec(at[0].dtype)
            wa = context.make_array(at[0])(context, builder, w_v)
            idxa = context.make_array(at[2])(context, builder, idx_v)
            vala = context.make_array(at[3])(context, builder, val_v)
            da = context.make_array(at[7])(context, builder, d_v)
            offs = [builder.add(j0_v, _I64(vt.lanes * v)) for v in range(nv)]
            ds = [builder.load(vt.ptr(builder, da.data, off), align=4) for off in offs]
            jt = builder.add(j0_v, _I64(vt.lanes * nv))
            wnet, s1 = _row_base(builder, wa, net_v)
            with cgutils.for_range(builder, nnz_v) as loop:
                k = builder.add(start_v, loop.index)
                row = _row(builder, wnet, s1, builder.load(builder.gep(idxa.data, [k])), vt.elem)
                xs = builder.fmul(lr_v, builder.load(builder.gep(vala.data, [k])))  # lr * val[k], in float64
                x = vt.splat(builder, xs)
                for off, dv in zip(offs, ds):
                    p = vt.ptr(builder, row, off)
                    builder.store(vt.mul_sub(builder, builder.load(p, align=4), x, dv), p, align=4)
                xe = builder.fptrunc(xs, vt.elem) if vt.fused else xs
                with cgutils.for_range(builder, tail_v) as lane:
                    j = builder.add(jt, lane.index)
                    p = builder.gep(row, [j])
                    dj = builder.load(builder.gep(da.data, [j]))
                    old = builder.load(p)
                    if vt.fused:
                        fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(vt.elem, [vt.elem] * 3), "llvm.fma.f32")
                        new = builder.call(fn, [builder.fneg(xe), dj, old])
                    else:
                        new = builder.fsub(old, builder.fmul(xe, dj))
                    builder.store(new, p)
            return context.get_dummy_value()

        return sig, codegen

    return step


_acc1, _acc2, _acc3, _acc4, _acc5, _acc6, _acc7, _acc8 = (_make_accumulate(nv) for nv in range(1, 9))
_step0, _step1, _step2, _step3, _step4, _step5, _step6, _step7, _step8 = (_make_step(nv) for nv in range(9))


@inline_kernel
def _accumulate_block(out, init, w, net, idx, val, start, nnz, j0, jlast, nv):
    if nv == 1:
        _acc1(out, init, w, net, idx, val, start, nnz, j0, jlast)
    elif nv == 2:
        _acc2(out, init, w, net, idx, val, start, nnz, j0, jlast)
    elif nv == 3:
        _acc3(out, init, w, net, idx, val, start, nnz, j0, jlast)
    elif nv == 4:
        _acc4(out, init, w, net, idx, val, start, nnz, j0, jlast)
    elif nv == 5:
        _acc5(out, init, w, net, idx, val, start, nnz, j0, jlast)
    elif nv == 6:
        _acc6(out, init, w, net, idx, val, start, nnz, j0, jlast)
    elif nv == 7:
        _acc7(out, init, w, net, idx, val, start, nnz, j0, jlast)
    else:
        _acc8(out, init, w, net, idx, val, start, nnz, j0, jlast)


@inline_kernel
def _step_block(w, net, idx, val, start, nnz, lr, d, j0, tail, nv):
    if nv == 0:
        _step0(w, net, idx, val, start, nnz, lr, d, j0, tail)
    elif nv == 1:
        _step1(w, net, idx, val, start, nnz, lr, d, j0, tail)
    elif nv == 2:
        _step2(w, net, idx, val, start, nnz, lr, d, j0, tail)
    elif nv == 3:
        _step3(w, net, idx, val, start, nnz, lr, d, j0, tail)
    elif nv == 4:
        _step4(w, net, idx, val, start, nnz, lr, d, j0, tail)
    elif nv == 5:
        _step5(w, net, idx, val, start, nnz, lr, d, j0, tail)
    elif nv == 6:
        _step6(w, net, idx, val, start, nnz, lr, d, j0, tail)
    elif nv == 7:
        _step7(w, net, idx, val, start, nnz, lr, d, j0, tail)
    else:
        _step8(w, net, idx, val, start, nnz, lr, d, j0, tail)


@inline_kernel
def _same_contiguous(w, a, b) -> bool:
    """Rows of w, a and b contiguous, all of one float type (the vector kernels' assumptions)."""
    return (w.strides[2] == w.itemsize and a.strides[0] == a.itemsize and b.strides[0] == b.itemsize
            and a.itemsize == w.itemsize and b.itemsize == w.itemsize)


@inline_kernel
def accumulate_rows(out, init, w, net: int, idx, val, start: int, nnz: int) -> None:
    """out[j] = init[j] + sum_k w[net, idx[k], j] * val[k] over k = start..start+nnz-1, in that
    order, for j < len(out). out (H,), init (>= H,), w (nets, D, H), idx/val sparse (val float64).
    ``init`` may be ``out``."""
    hdim = out.shape[0]
    lanes = VECTOR_BYTES // w.itemsize
    if hdim < lanes or not _same_contiguous(w, out, init):
        for j in range(hdim):
            out[j] = init[j]
        for k in range(start, start + nnz):
            i = idx[k]
            v = val[k]
            for j in range(hdim):
                out[j] += w[net, i, j] * v
        return
    j0 = 0
    while hdim - j0 > 8 * lanes:
        _acc8(out, init, w, net, idx, val, start, nnz, j0, j0 + 7 * lanes)
        j0 += 8 * lanes
    _accumulate_block(out, init, w, net, idx, val, start, nnz, j0, hdim - lanes, (hdim - j0 + lanes - 1) // lanes)


@inline_kernel
def step_rows(w, net: int, idx, val, start: int, nnz: int, lr: float, d) -> None:
    """w[net, idx[k], j] -= (lr * val[k]) * d[j] for k = start..start+nnz-1 (in order) and
    j < len(d)."""
    hdim = d.shape[0]
    lanes = VECTOR_BYTES // w.itemsize
    if not _same_contiguous(w, d, d):
        for k in range(start, start + nnz):
            i = idx[k]
            v = lr * val[k]
            for j in range(hdim):
                w[net, i, j] -= v * d[j]
        return
    j0 = 0
    while hdim - j0 >= 8 * lanes:
        _step8(w, net, idx, val, start, nnz, lr, d, j0, 0)
        j0 += 8 * lanes
    if j0 < hdim:
        _step_block(w, net, idx, val, start, nnz, lr, d, j0, (hdim - j0) % lanes, (hdim - j0) // lanes)


@intrinsic
def _nonzero_mask(typingctx, x, k0):
    """Bit l set where x[k0 + l] != 0.0 (l < 8; x float64)."""
    sig = types.int64(x, k0)

    def codegen(context, builder, signature, args):
        vt = _Vec(types.float64)
        xa = context.make_array(signature.args[0])(context, builder, args[0])
        v = builder.load(vt.ptr(builder, xa.data, args[1]), align=8)
        ne = builder.fcmp_unordered("!=", v, ir.Constant(vt.vec, [0.0] * LANES))  # as x != 0.0: nan counts
        return builder.zext(builder.bitcast(ne, ir.IntType(LANES)), _I64)

    return sig, codegen


@inline_kernel
def nonzeros(x, idx, val) -> int:
    """The non-zero entries of the dense float64 x, in index order, into idx/val; returns how many.
    Blocks of 8 zeros (most of an input vector) cost one compare."""
    d = x.shape[0]
    nnz = 0
    k0 = 0
    if x.strides[0] == x.itemsize:
        while k0 + LANES <= d:
            m = _nonzero_mask(x, k0)
            if m != 0:
                for lane in range(LANES):  # writes up to 8 slots ahead of nnz <= k0: within the arrays
                    idx[nnz] = k0 + lane
                    val[nnz] = x[k0 + lane]
                    nnz += (m >> lane) & 1
            k0 += LANES
    for k in range(k0, d):
        if x[k] != 0.0:
            idx[nnz] = k
            val[nnz] = x[k]
            nnz += 1
    return nnz
