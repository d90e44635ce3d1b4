//! The parallel gathers the reorders are made of: `out[k] = old[perm[k]]` for one field,
//! or for two or three fields in one loop (each loop joins the workers once).

use super::cheap_part;

/// Reorders one field; an empty field (an equation that is off) stays empty. In parallel
/// (a gather: each new slot reads its old one), so the reorder is not a serial part of
/// every step.
pub(super) fn permute_field<T: Copy + Send + Sync>(
    field: &mut Vec<T>,
    perm: &[u32],
    scratch: &mut Vec<T>,
) {
    use rayon::prelude::*;
    if field.is_empty() {
        return;
    }
    // A plain gather loop a block, not `par_extend`, which goes through rayon's collect
    // consumer at several instructions an element. The scratch is the field swapped out by
    // the last call of its type (or a lent buffer), so after the first step it has at least
    // the length, and `resize` writes nothing (cutting it, after a removal, writes nothing
    // either).
    scratch.resize(perm.len(), field[0]);
    let old = &*field;
    let part = cheap_part(perm.len());
    scratch
        .par_chunks_mut(part)
        .zip(perm.par_chunks(part))
        .for_each(|(out, perm)| gather(out, old, perm));
    std::mem::swap(field, scratch);
}

/// One part of a reorder: `out[k] = old[perm[k]]`. Every reorder loop calls it, a field
/// after another within its part.
#[inline(always)]
pub(super) fn gather<T: Copy>(out: &mut [T], old: &[T], perm: &[u32]) {
    for (o, &p) in out.iter_mut().zip(perm) {
        *o = old[p as usize];
    }
}

/// Three fields of the same length reordered in one parallel loop, each with a scratch of
/// its own: [`permute_field`] three times with one join of the workers, which on a small
/// fluid costs as much as a loop's work (the state's reorder takes three loops, not seven).
pub(super) fn permute_three<A: Copy + Send + Sync, B: Copy + Send + Sync, C: Copy + Send + Sync>(
    perm: &[u32],
    (a, a_scratch): (&mut Vec<A>, &mut Vec<A>),
    (b, b_scratch): (&mut Vec<B>, &mut Vec<B>),
    (c, c_scratch): (&mut Vec<C>, &mut Vec<C>),
) {
    use rayon::prelude::*;
    if a.is_empty() {
        return; // no particle: nothing to reorder
    }
    let part = cheap_part(perm.len());
    a_scratch.resize(perm.len(), a[0]);
    b_scratch.resize(perm.len(), b[0]);
    c_scratch.resize(perm.len(), c[0]);
    let (old_a, old_b, old_c) = (&*a, &*b, &*c);
    perm.par_chunks(part)
        .zip(a_scratch.par_chunks_mut(part))
        .zip(
            b_scratch
                .par_chunks_mut(part)
                .zip(c_scratch.par_chunks_mut(part)),
        )
        .for_each(|((perm, out_a), (out_b, out_c))| {
            gather(out_a, old_a, perm);
            gather(out_b, old_b, perm);
            gather(out_c, old_c, perm);
        });
    std::mem::swap(a, a_scratch);
    std::mem::swap(b, b_scratch);
    std::mem::swap(c, c_scratch);
}

/// [`permute_three`] for two fields.
pub(super) fn permute_two<A: Copy + Send + Sync, B: Copy + Send + Sync>(
    perm: &[u32],
    (a, a_scratch): (&mut Vec<A>, &mut Vec<A>),
    (b, b_scratch): (&mut Vec<B>, &mut Vec<B>),
) {
    use rayon::prelude::*;
    if a.is_empty() {
        return; // no particle: nothing to reorder
    }
    let part = cheap_part(perm.len());
    a_scratch.resize(perm.len(), a[0]);
    b_scratch.resize(perm.len(), b[0]);
    let (old_a, old_b) = (&*a, &*b);
    perm.par_chunks(part)
        .zip(
            a_scratch
                .par_chunks_mut(part)
                .zip(b_scratch.par_chunks_mut(part)),
        )
        .for_each(|(perm, (out_a, out_b))| {
            gather(out_a, old_a, perm);
            gather(out_b, old_b, perm);
        });
    std::mem::swap(a, a_scratch);
    std::mem::swap(b, b_scratch);
}
