//! The buffers a dispatch of [`GpuContext::eval`](super::GpuContext::eval)
//! uses (arguments, results, their read-back copy, the item count and the
//! bind group of the four), kept for the next call instead of created and
//! dropped with each one.
//!
//! The policy: a set is returned to the pool only after its dispatch has
//! finished and been read (a call that fails or times out drops its set:
//! the GPU may still use it). At most [`BUFFER_POOL_SETS`] sets and
//! [`BUFFER_POOL_BYTES`] bytes are kept, the least recently used dropped
//! first; a set larger than the byte bound alone is never kept. Sizes are
//! rounded up to a power of two (at least 256 bytes), so calls of similar
//! sizes share a set. A kept set's results are zeroed before its next
//! dispatch (the part that call reads back), as a new buffer's are, so a
//! word a shader leaves unwritten never carries another call's result.
//! [`GpuContext::release_buffers`](super::GpuContext::release_buffers)
//! drops them all.

/// How many sets of dispatch buffers a context keeps: a call over one
/// dispatch uses one set, a call split into several dispatches two (one
/// chunk in flight while the one before is read), so four serve four
/// one-dispatch calls on different threads at once, or two split ones.
pub const BUFFER_POOL_SETS: usize = 4;

/// How many bytes of dispatch buffers a context keeps at most (the sum of
/// its kept sets' buffers).
pub const BUFFER_POOL_BYTES: u64 = 256 << 20;

/// The smallest buffer size a set is made with.
const MIN_BYTES: u64 = 256;

/// The buffers of one dispatch.
pub(crate) struct DispatchBuffers {
    pub(crate) input: wgpu::Buffer,
    pub(crate) output: wgpu::Buffer,
    pub(crate) readback: wgpu::Buffer,
    pub(crate) count: wgpu::Buffer,
    pub(crate) bind: wgpu::BindGroup,
}

/// `needed` rounded up to a power of two (at least [`MIN_BYTES`]), or
/// `needed` itself where the power of two would pass `max`.
fn rounded(needed: u64, max: u64) -> u64 {
    let r = needed.max(MIN_BYTES).next_power_of_two();
    if r > max {
        needed.max(4)
    } else {
        r
    }
}

impl DispatchBuffers {
    /// A set for `in_bytes` of arguments and `out_bytes` of results
    /// (rounded up, within `max`, the device's storage binding limit).
    pub(crate) fn new(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        in_bytes: u64,
        out_bytes: u64,
        max: u64,
    ) -> DispatchBuffers {
        let buffer = |label, size, usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage,
                mapped_at_creation: false,
            })
        };
        use wgpu::BufferUsages as U;
        let (in_bytes, out_bytes) = (rounded(in_bytes, max), rounded(out_bytes, max));
        let input = buffer("kernel input", in_bytes, U::STORAGE | U::COPY_DST);
        let output = buffer(
            "kernel output",
            out_bytes,
            U::STORAGE | U::COPY_SRC | U::COPY_DST,
        );
        let readback = buffer("readback", out_bytes, U::MAP_READ | U::COPY_DST);
        let count = buffer("kernel count", 16, U::UNIFORM | U::COPY_DST);
        let bind = super::buffers_bind_group(
            device,
            layout,
            "kernel bindings",
            &[&input, &output, &count],
        );
        DispatchBuffers {
            input,
            output,
            readback,
            count,
            bind,
        }
    }
}

/// What the pool needs of a set: its size, and whether a call fits it.
pub(crate) trait Set {
    /// Whether this set holds `in_bytes` of arguments and `out_bytes` of
    /// results.
    fn fits(&self, in_bytes: u64, out_bytes: u64) -> bool;
    /// The bytes its buffers hold.
    fn bytes(&self) -> u64;
}

impl Set for DispatchBuffers {
    fn fits(&self, in_bytes: u64, out_bytes: u64) -> bool {
        self.input.size() >= in_bytes && self.output.size() >= out_bytes
    }

    fn bytes(&self) -> u64 {
        self.input.size() + self.output.size() + self.readback.size() + self.count.size()
    }
}

/// The kept sets, least recently used first.
pub(crate) struct BufferPool<S = DispatchBuffers> {
    sets: Vec<S>,
}

impl<S> Default for BufferPool<S> {
    fn default() -> Self {
        BufferPool { sets: Vec::new() }
    }
}

impl<S: Set> BufferPool<S> {
    /// The smallest kept set that fits, taken out of the pool.
    pub(crate) fn take(&mut self, in_bytes: u64, out_bytes: u64) -> Option<S> {
        let i = self
            .sets
            .iter()
            .enumerate()
            .filter(|(_, s)| s.fits(in_bytes, out_bytes))
            .min_by_key(|(_, s)| s.bytes())
            .map(|(i, _)| i)?;
        Some(self.sets.remove(i))
    }

    /// Keeps `set` (its dispatch finished and was read) as the most
    /// recently used, dropping the least recently used beyond the bounds.
    pub(crate) fn give(&mut self, set: S) {
        if set.bytes() > BUFFER_POOL_BYTES {
            return;
        }
        self.sets.push(set);
        while self.sets.len() > BUFFER_POOL_SETS || self.bytes() > BUFFER_POOL_BYTES {
            self.sets.remove(0);
        }
    }

    /// The bytes the kept sets hold.
    pub(crate) fn bytes(&self) -> u64 {
        self.sets.iter().map(S::bytes).sum()
    }

    /// How many sets are kept.
    pub(crate) fn len(&self) -> usize {
        self.sets.len()
    }

    /// Drops every kept set.
    pub(crate) fn clear(&mut self) {
        self.sets.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::{rounded, BufferPool, Set, BUFFER_POOL_BYTES, BUFFER_POOL_SETS};

    /// A set of `(input, output)` bytes, as the pool sees one.
    #[derive(Debug, PartialEq)]
    struct Sized(u64, u64);

    impl Set for Sized {
        fn fits(&self, i: u64, o: u64) -> bool {
            self.0 >= i && self.1 >= o
        }
        fn bytes(&self) -> u64 {
            self.0 + 2 * self.1 + 16
        }
    }

    #[test]
    fn a_call_takes_the_smallest_kept_set_that_fits_it() {
        let mut pool = BufferPool::default();
        assert_eq!(pool.take(1, 1), None);
        pool.give(Sized(1024, 1024));
        pool.give(Sized(256, 256));
        pool.give(Sized(4096, 256));
        assert_eq!(pool.take(200, 200), Some(Sized(256, 256)));
        // Both sizes must fit: 2048 in and 512 out fit neither (1024, 1024)
        // nor (4096, 256).
        assert_eq!(pool.take(2048, 512), None);
        assert_eq!(pool.take(1000, 1000), Some(Sized(1024, 1024)));
        assert_eq!(pool.len(), 1);
        pool.clear();
        assert_eq!((pool.len(), pool.bytes()), (0, 0));
    }

    #[test]
    fn the_pool_keeps_at_most_its_sets_and_bytes_dropping_the_least_recently_used() {
        let mut pool = BufferPool::default();
        for k in 0..BUFFER_POOL_SETS as u64 + 3 {
            pool.give(Sized(256 << k, 256));
        }
        assert_eq!(pool.len(), BUFFER_POOL_SETS);
        // The oldest went first: the smallest kept now is the fourth given.
        assert_eq!(pool.take(1, 1), Some(Sized(256 << 3, 256)));
        // A set larger than the bound alone is not kept, and does not push
        // the others out.
        let before = pool.len();
        pool.give(Sized(BUFFER_POOL_BYTES, 1));
        assert_eq!(pool.len(), before);
        // Sets that together pass the bound: the older ones make room.
        pool.clear();
        let third = BUFFER_POOL_BYTES / 3;
        for _ in 0..3 {
            pool.give(Sized(third, 0));
        }
        assert_eq!(
            pool.len(),
            2,
            "three thirds and their counts pass the bound"
        );
        assert!(pool.bytes() <= BUFFER_POOL_BYTES);
    }

    #[test]
    fn sizes_round_up_to_a_power_of_two_within_the_limit() {
        assert_eq!(rounded(0, 1 << 20), 256);
        assert_eq!(rounded(257, 1 << 20), 512);
        assert_eq!(rounded(1 << 12, 1 << 20), 1 << 12);
        // Past the limit the size is the one needed (which the caller keeps
        // within the limit).
        assert_eq!(rounded(600_000, 1 << 19), 600_000);
        assert_eq!(rounded(0, 100), 4);
    }
}
