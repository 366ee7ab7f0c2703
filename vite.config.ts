import { defineConfig } from 'vite';
import { resolve } from 'node:path';
import { SERVER_CSP } from './src/app/csp.ts';

const headers = { 'Content-Security-Policy': SERVER_CSP, 'X-Content-Type-Options': 'nosniff' };

// Pages: the app (index.html), the render benchmark (bench.html) and the render demo (demo.html).
export default defineConfig({
  // relative asset URLs: the built site works from any folder of any static web server
  base: './',
  server: { host: '127.0.0.1', port: 5173, headers },
  preview: { host: '127.0.0.1', port: 4173, headers },
  build: {
    target: 'es2022',
    // three.js alone is about 770 kB minified (200 kB gzipped): expected, not worth a warning
    chunkSizeWarningLimit: 1024,
    rollupOptions: {
      input: {
        main: resolve(import.meta.dirname, 'index.html'),
        bench: resolve(import.meta.dirname, 'bench.html'),
        demo: resolve(import.meta.dirname, 'demo.html'),
      },
    },
  },
  // Scan every page and pre-bundle the big dependencies at start-up, so a first visit never
  // triggers a re-optimization reload (browser tests open several pages at once).
  optimizeDeps: {
    entries: ['index.html', 'bench.html', 'demo.html'],
    include: ['three', 'three-mesh-bvh', 'zod'],
  },
  worker: { format: 'es' },
});
