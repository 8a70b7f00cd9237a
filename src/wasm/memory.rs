//! Room in wasm memory, checked before a large allocation is made.
//!
//! When an allocation fails inside wasm, Rust aborts: the call ends in `RuntimeError:
//! unreachable`, and the object it was called on stays borrowed forever, so it can be
//! neither used nor freed. The façade therefore asks for the memory a large object will
//! need first, with `try_reserve`, which fails softly: the call throws `out of memory: N MB
//! needed …` and everything else stays as it was. The memory asked for is given back at
//! once, so the allocator reuses it for the object made right after.

use crate::error::{Error, Result};

/// Checks that `bytes` can be allocated now, or says how much is missing for `what`.
///
/// ```
/// use cosine_astar::wasm::memory::reserve;
/// assert!(reserve(1 << 20, "a test").is_ok());
/// let e = reserve(u64::MAX, "a test").unwrap_err().to_string();
/// assert!(e.starts_with("out of memory:") && e.contains("MB needed for a test"), "{e}");
/// ```
pub fn reserve(bytes: u64, what: &str) -> Result<()> {
    let too_much = || {
        Error::Parameter(format!(
            "out of memory: {} MB needed for {what} (free other searches or grids with .free(), or use a smaller map)",
            bytes.div_ceil(1 << 20)
        ))
    };
    let n = usize::try_from(bytes).map_err(|_| too_much())?;
    let fits = || Vec::<u8>::new().try_reserve_exact(n).is_ok();
    // The planners kept for reuse (`session::release_pool`) go first.
    if fits() || (super::session::release_pool() > 0 && fits()) {
        Ok(())
    } else {
        Err(too_much())
    }
}

/// Bytes a search over `cells` cells needs, its own copy of the grid included: per cell a
/// state byte, g, h and the parent (21 bytes), the copies of the grid (2), and room for
/// OPEN and the vectors' growth.
pub fn search_bytes(cells: u64) -> u64 {
    cells * 48
}
