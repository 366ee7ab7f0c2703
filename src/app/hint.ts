// The first-visit hint over the view: how to start, and where the help is. It goes at the first
// finished stroke and stays gone on later visits (a flag in localStorage).
const SEEN_KEY = 'hairsketch.hint-seen';

export const HINT_TEXT = 'Draw from the scalp down to grow hair; press ? for help';

function seen(): boolean {
  try {
    return localStorage.getItem(SEEN_KEY) === '1';
  } catch {
    return false; // storage may be blocked: show the hint each visit
  }
}

export function createHint(parent: HTMLElement): { strokeDone(): void; readonly shown: boolean } {
  const el = document.createElement('div');
  el.id = 'hint';
  el.textContent = HINT_TEXT;
  el.hidden = seen();
  parent.appendChild(el);
  return {
    get shown() {
      return !el.hidden;
    },
    strokeDone() {
      if (el.hidden) return;
      el.hidden = true;
      try {
        localStorage.setItem(SEEN_KEY, '1');
      } catch {
        /* not stored: it shows again next visit */
      }
    },
  };
}
