// The offline and update flow, over the few parts of the service-worker
// API it uses (tests give fakes): a new version that finished installing
// while this page is controlled by an older one is offered, and taken when
// the user asks (the worker skips waiting, the page reloads once).
export interface WorkerLike {
  state: string;
  postMessage(msg: unknown): void;
  addEventListener(type: 'statechange', fn: () => void): void;
}

export interface RegistrationLike {
  waiting: WorkerLike | null;
  installing: WorkerLike | null;
  addEventListener(type: 'updatefound', fn: () => void): void;
}

/**
 * Call `offer` with a take() for each waiting new version. `controlled`
 * says whether an older version runs this page (the first install is not
 * an update).
 */
export function watchForUpdates(reg: RegistrationLike, controlled: () => boolean, offer: (take: () => void) => void): void {
  const offerFor = (w: WorkerLike | null) => {
    if (!w || !controlled()) return;
    offer(() => w.postMessage('skip-waiting'));
  };
  const track = (w: WorkerLike | null) =>
    w?.addEventListener('statechange', () => {
      if (w.state === 'installed') offerFor(w);
    });
  offerFor(reg.waiting);
  track(reg.installing);
  reg.addEventListener('updatefound', () => track(reg.installing));
}
