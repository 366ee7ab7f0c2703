// The page: placeholder until the app and renderer land.
const root = document.getElementById('app')!;
root.textContent = 'hairsketch';
