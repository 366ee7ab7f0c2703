// The line that says another tab has this work, with the button that takes it over here.
import type { TabState } from './tab-lock.ts';

export const TAB_TEXT: Record<Exclude<TabState, 'writer'>, string> = {
  'open-elsewhere': 'This work is open in another tab; changes made here are not saved.',
  'taken-over': 'Another tab took over this work; changes made here are no longer saved.',
};

export function createTabBanner(parent: HTMLElement, takeOver: () => Promise<void>): (state: TabState) => void {
  const el = Object.assign(document.createElement('div'), { id: 'tab-banner', hidden: true });
  const text = document.createElement('span');
  const button = Object.assign(document.createElement('button'), {
    id: 'btn-take-over',
    textContent: 'Take over here',
    title: 'Continue this work in this tab: the other tab stores its last edit and stops saving',
  });
  button.addEventListener('click', () => {
    button.disabled = true;
    text.textContent = 'Taking over…';
    void takeOver().finally(() => (button.disabled = false));
  });
  el.append(text, button);
  parent.append(el);
  return (state) => {
    el.hidden = state === 'writer';
    if (state !== 'writer') text.textContent = TAB_TEXT[state];
  };
}
