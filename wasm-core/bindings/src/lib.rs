//! wasm-bindgen layer over `recon`.
