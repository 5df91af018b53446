// Letting go of a buffer's memory at once rather than at the next garbage
// collection. Once a photo's bytes or a silhouette's arrays have been
// copied into the WebAssembly memory, the JavaScript copy is dead weight,
// but the arguments object that holds it stays alive for the whole call
// (a reconstruction of 72 photos holds ~60 MB of them for its ~10 s);
// transferring a buffer to a zero-length one frees its memory now
// (ArrayBuffer.prototype.transfer, Chromium 114 and Node 22). Where the
// engine has no `transfer` this does nothing and the collector frees it
// as before.

type Transferable = ArrayBuffer & { transfer?: (length?: number) => ArrayBuffer };

/**
 * Free the memory of `a`'s buffer now. Only for a buffer nobody else reads
 * again: its arrays are left empty (length 0). A view on part of a larger
 * buffer is left alone (the rest may be someone else's).
 */
export function release(a: ArrayBufferView | null | undefined): void {
  const buf = a?.buffer as Transferable | undefined;
  if (!a || !buf || !(buf instanceof ArrayBuffer) || typeof buf.transfer !== 'function') return;
  if (buf.byteLength === 0 || a.byteOffset !== 0 || a.byteLength !== buf.byteLength) return;
  try {
    buf.transfer(0);
  } catch {
    // Not detachable (a WebAssembly memory's buffer): the collector's, as before.
  }
}
