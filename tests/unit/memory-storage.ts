// The part of the Web Storage API the app uses (getItem, setItem), kept in
// a Map: the saved set-up and rig profiles tested without a browser.
export class MemoryStorage {
  data = new Map<string, string>();
  getItem(k: string) {
    return this.data.get(k) ?? null;
  }
  setItem(k: string, val: string) {
    this.data.set(k, val);
  }
}
