"""Register-blocked row kernels for the networks' sparse layers, exact to the scalar loops.

The hidden layer of a sparse input is ``h = b + sum_k w[idx_k] * val_k``, and its SGD step is
``w[idx_k] -= (lr * val_k) * delta``, over rows of H = 50 hidden units. Written as plain loops
(k outer, j inner) numba vectorises the inner loop but keeps ``h`` in memory, so every input row
loads, adds and stores all of ``h`` again (it cannot prove ``h`` and ``w`` apart). These kernels
emit the LLVM IR directly: the H accumulators (or H deltas) stay in vector registers of 8 doubles
(zmm with AVX-512, two ymm with AVX2) for the whole pass over the inputs.

Exactness: every lane does the same IEEE operations in the same order as the scalar loop
(``b[j]``, then ``+ w[idx_0, j] * val_0``, ``+ w[idx_1, j] * val_1``, ... one multiply then one
add each, no fused multiply-add: the IR carries no fast-math flags), so the results are the same
bits. When H is not a multiple of 8, the accumulation's last vector ends at H and overlaps the one
before it; the overlapping lanes compute the same values twice, so storing both is harmless. The
update cannot overlap (a lane would be stepped twice): its last H mod 8 lanes are stepped one by
one in the same pass. Rows must be contiguous along H (C-contiguous arrays): the callers check the strides and
fall back to the scalar loops otherwise (and for H < 8 in the accumulation).
"""

from __future__ import annotations

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic

from starcraft_rl.sim.jit import inline_kernel

LANES = 8
_F64 = ir.DoubleType()
_VEC = ir.VectorType(_F64, LANES)
_I64 = ir.IntType(64)
_SPLAT = ir.Constant(ir.VectorType(ir.IntType(32), LANES), [0] * LANES)


def _vec_ptr(builder, base, offset):
    return builder.bitcast(builder.gep(base, [offset]), _VEC.as_pointer())


def _splat(builder, x):
    v = builder.insert_element(cgutils.get_null_value(_VEC), x, _I64(0))
    return builder.shuffle_vector(v, v, _SPLAT)


def _row_base(builder, wa, net):
    """Byte address of w[net, 0, 0] and the byte stride of a row."""
    s0, s1, _ = cgutils.unpack_tuple(builder, wa.strides, 3)
    base = builder.bitcast(wa.data, ir.IntType(8).as_pointer())
    return builder.gep(base, [builder.mul(net, s0)]), s1


def _row(builder, wnet, s1, i):
    return builder.bitcast(builder.gep(wnet, [builder.mul(i, s1)]), _F64.as_pointer())


def _make_accumulate(nv: int):
    """out[j] = init[j] + sum_k w[net, idx[k], j] * val[k] (k = start..start+nnz-1 in order) for the
    lanes of nv vectors at j0, j0 + 8, ..., j0 + 8 (nv - 2) and jlast."""

    @intrinsic
    def accumulate(typingctx, out, init, w, net, idx, val, start, nnz, j0, jlast):
        sig = types.void(out, init, w, net, idx, val, start, nnz, j0, jlast)

        def codegen(context, builder, signature, args):
            out_v, init_v, w_v, net_v, idx_v, val_v, start_v, nnz_v, j0_v, jl_v = args
            at = signature.args
            outa = context.make_array(at[0])(context, builder, out_v)
            inita = context.make_array(at[1])(context, builder, init_v)
            wa = context.make_array(at[2])(context, builder, w_v)
            idxa = context.make_array(at[4])(context, builder, idx_v)
            vala = context.make_array(at[5])(context, builder, val_v)
            offs = [builder.add(j0_v, _I64(LANES * v)) for v in range(nv - 1)] + [jl_v]
            accs = []
            for off in offs:
                a = cgutils.alloca_once(builder, _VEC)  # promoted to a register
                builder.store(builder.load(_vec_ptr(builder, inita.data, off), align=8), a)
                accs.append(a)
            wnet, s1 = _row_base(builder, wa, net_v)
            with cgutils.for_range(builder, nnz_v) as loop:
                k = builder.add(start_v, loop.index)
                row = _row(builder, wnet, s1, builder.load(builder.gep(idxa.data, [k])))
                x = _splat(builder, builder.load(builder.gep(vala.data, [k])))
                for off, a in zip(offs, accs):
                    prod = builder.fmul(builder.load(_vec_ptr(builder, row, off), align=8), x)
                    builder.store(builder.fadd(builder.load(a), prod), a)
            for off, a in zip(offs, accs):
                builder.store(builder.load(a), _vec_ptr(builder, outa.data, off), align=8)
            return context.get_dummy_value()

        return sig, codegen

    return accumulate


def _make_step(nv: int):
    """w[net, idx[k], j] -= (lr * val[k]) * d[j] for the lanes of nv vectors at j0, j0 + 8, ... and
    the ``tail`` lanes after them one by one (in the same pass over k)."""

    @intrinsic
    def step(typingctx, w, net, idx, val, start, nnz, lr, d, j0, tail):
        sig = types.void(w, net, idx, val, start, nnz, lr, d, j0, tail)

        def codegen(context, builder, signature, args):
            w_v, net_v, idx_v, val_v, start_v, nnz_v, lr_v, d_v, j0_v, tail_v = args
            at = signature.args
            wa = context.make_array(at[0])(context, builder, w_v)
            idxa = context.make_array(at[2])(context, builder, idx_v)
            vala = context.make_array(at[3])(context, builder, val_v)
            da = context.make_array(at[7])(context, builder, d_v)
            offs = [builder.add(j0_v, _I64(LANES * v)) for v in range(nv)]
            ds = [builder.load(_vec_ptr(builder, da.data, off), align=8) for off in offs]
            jt = builder.add(j0_v, _I64(LANES * nv))
            wnet, s1 = _row_base(builder, wa, net_v)
            with cgutils.for_range(builder, nnz_v) as loop:
                k = builder.add(start_v, loop.index)
                row = _row(builder, wnet, s1, builder.load(builder.gep(idxa.data, [k])))
                xs = builder.fmul(lr_v, builder.load(builder.gep(vala.data, [k])))
                x = _splat(builder, xs)
                for off, dv in zip(offs, ds):
                    p = _vec_ptr(builder, row, off)
                    builder.store(builder.fsub(builder.load(p, align=8), builder.fmul(x, dv)), p, align=8)
                with cgutils.for_range(builder, tail_v) as lane:
                    j = builder.add(jt, lane.index)
                    p = builder.gep(row, [j])
                    builder.store(builder.fsub(builder.load(p), builder.fmul(xs, builder.load(builder.gep(da.data, [j])))), p)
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
def _contiguous(w, a, b) -> bool:
    return w.strides[2] == w.itemsize and a.strides[0] == a.itemsize and b.strides[0] == b.itemsize


@inline_kernel
def accumulate_rows(out, init, w, net: int, idx, val, start: int, nnz: int) -> None:
    """out[j] = init[j] + sum_k w[net, idx[k], j] * val[k] over k = start..start+nnz-1, in that
    order, for j < len(out). out (H,), init (>= H,), w (nets, D, H), idx/val sparse. ``init`` may
    be ``out``."""
    hdim = out.shape[0]
    if hdim < LANES or not _contiguous(w, out, init):
        for j in range(hdim):
            out[j] = init[j]
        for k in range(start, start + nnz):
            i = idx[k]
            v = val[k]
            for j in range(hdim):
                out[j] += w[net, i, j] * v
        return
    j0 = 0
    while hdim - j0 > 8 * LANES:
        _acc8(out, init, w, net, idx, val, start, nnz, j0, j0 + 7 * LANES)
        j0 += 8 * LANES
    _accumulate_block(out, init, w, net, idx, val, start, nnz, j0, hdim - LANES, (hdim - j0 + LANES - 1) // LANES)


@inline_kernel
def step_rows(w, net: int, idx, val, start: int, nnz: int, lr: float, d) -> None:
    """w[net, idx[k], j] -= (lr * val[k]) * d[j] for k = start..start+nnz-1 (in order) and
    j < len(d)."""
    hdim = d.shape[0]
    if hdim < LANES or not _contiguous(w, d, d):
        for k in range(start, start + nnz):
            i = idx[k]
            v = lr * val[k]
            for j in range(hdim):
                w[net, i, j] -= v * d[j]
        return
    j0 = 0
    while hdim - j0 >= 8 * LANES:
        _step8(w, net, idx, val, start, nnz, lr, d, j0, 0)
        j0 += 8 * LANES
    if j0 < hdim:
        _step_block(w, net, idx, val, start, nnz, lr, d, j0, (hdim - j0) % LANES, (hdim - j0) // LANES)


@intrinsic
def _nonzero_mask(typingctx, x, k0):
    """Bit l set where x[k0 + l] != 0.0 (l < 8)."""
    sig = types.int64(x, k0)

    def codegen(context, builder, signature, args):
        xa = context.make_array(signature.args[0])(context, builder, args[0])
        v = builder.load(_vec_ptr(builder, xa.data, args[1]), align=8)
        ne = builder.fcmp_unordered("!=", v, ir.Constant(_VEC, [0.0] * LANES))  # as x != 0.0: nan counts
        return builder.zext(builder.bitcast(ne, ir.IntType(LANES)), _I64)

    return sig, codegen


@inline_kernel
def nonzeros(x, idx, val) -> int:
    """The non-zero entries of the dense x, in index order, into idx/val; returns how many. Blocks
    of 8 zeros (most of an input vector) cost one compare."""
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
