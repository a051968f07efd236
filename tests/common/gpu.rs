//! What the GPU tests share: a native offscreen device, lavapipe where the
//! machine has no GPU (`cargo xtask test` installs Debian's
//! mesa-vulkan-drivers), and one kept for a whole test binary.

use rainpane::render::Offscreen;
use std::sync::Mutex;

/// A fresh offscreen renderer, or a panic that says what to install.
pub fn offscreen() -> Offscreen {
    Offscreen::new().unwrap_or_else(|e| {
        panic!(
            "{e}. The GPU tests need an adapter; on a machine without a GPU install \
             Debian's mesa-vulkan-drivers (lavapipe), as `cargo xtask test` does."
        )
    })
}

// One device for a binary's tests: lavapipe is happier with one at a time.
static SHARED: Mutex<Option<Offscreen>> = Mutex::new(None);

/// Runs `f` on the binary's one shared renderer, made on first use; its
/// tests take turns.
pub fn with_gpu<T>(f: impl FnOnce(&mut Offscreen) -> T) -> T {
    let mut guard = SHARED.lock().unwrap_or_else(|e| e.into_inner());
    f(guard.get_or_insert_with(offscreen))
}
