// One tab writes the autosave at a time. The tab holding a Web Lock is the writer; a tab opened
// on the same work while another holds it says so and offers to take over. Taking over asks the
// writer (BroadcastChannel) to store its last edit and let go; the lock then passes, and the
// new writer reads the work back from the autosave. The old tab says it has stopped saving. So
// two tabs never interleave writes. Where the browser has no Web Locks, every tab writes (as
// before).

const LOCK = 'hairsketch-autosave';
const CHANNEL = 'hairsketch-tabs';
/** How long a take-over waits for the writer to let go before taking the lock anyway. */
const STEAL_AFTER_MS = 5000;
/** Asking again at start-up: a page being reloaded lets go as it unloads. */
const RETRIES = 3,
  RETRY_MS = 250;

export type TabState = 'writer' | 'open-elsewhere' | 'taken-over';

export interface TabLockHost {
  /** Stores what is not yet stored; called before this tab lets go. */
  flush(): Promise<void>;
  /** This tab became the writer by taking over: bring the work back from the autosave. */
  resume(): Promise<void>;
  /** The state changed (show or hide the banner). */
  changed(state: TabState): void;
}

export interface TabLock {
  readonly state: TabState;
  /** Whether this tab may write the autosave now. */
  readonly writing: boolean;
  /** Asks the writer to let go and becomes the writer (resolves once it is). */
  takeOver(): Promise<void>;
}

type Message = { type: 'take-over' };

export async function startTabLock(host: TabLockHost): Promise<TabLock> {
  const locks = typeof navigator !== 'undefined' ? navigator.locks : undefined;
  let state: TabState = 'writer';
  let release: (() => void) | null = null;
  const set = (s: TabState): void => {
    state = s;
    host.changed(s);
  };

  const lock: TabLock = {
    get state() {
      return state;
    },
    get writing() {
      return state === 'writer';
    },
    takeOver,
  };
  if (!locks) return lock;

  const channel = new BroadcastChannel(CHANNEL);
  channel.onmessage = (e: MessageEvent<Message>) => {
    if (e.data?.type !== 'take-over' || state !== 'writer' || !release) return;
    const let_go = release;
    release = null;
    // store the last edit first, then stop writing, then let go
    void host
      .flush()
      .catch(() => {})
      .then(() => {
        set('taken-over');
        let_go();
      });
  };

  /** Asks for the lock and keeps it until release() is called; resolves whether it was granted. */
  function hold(options: LockOptions): Promise<boolean> {
    return new Promise<boolean>((granted) => {
      let mine: (() => void) | null = null;
      locks!
        .request(LOCK, options, (l) => {
          if (!l) {
            granted(false);
            return undefined;
          }
          granted(true);
          return new Promise<void>((r) => {
            mine = r;
            release = r;
          });
        })
        .catch(() => {
          granted(false);
          // the lock was taken from this tab by a take-over that did not wait: stop writing
          if (mine && release === mine) {
            release = null;
            if (state === 'writer') set('taken-over');
          }
        });
    });
  }

  async function takeOver(): Promise<void> {
    if (state === 'writer') return;
    channel.postMessage({ type: 'take-over' } satisfies Message);
    const waiting = new AbortController();
    const waited = hold({ signal: waiting.signal });
    const late = new Promise<'late'>((r) => setTimeout(() => r('late'), STEAL_AFTER_MS));
    // a writer that does not answer (a frozen tab) loses the lock anyway
    if ((await Promise.race([waited, late])) === 'late' && release === null) {
      waiting.abort();
      await hold({ steal: true });
    }
    await host.resume();
    set('writer');
  }

  // A reload's previous page may still hold the lock for a moment while it unloads: ask again a
  // few times before saying the work is open elsewhere.
  for (let attempt = 0; ; attempt++) {
    if (await hold({ ifAvailable: true })) break;
    if (attempt === RETRIES) {
      set('open-elsewhere');
      break;
    }
    await new Promise((r) => setTimeout(r, RETRY_MS));
  }
  return lock;
}
