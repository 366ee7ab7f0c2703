// The pages' Content-Security-Policy: everything from the app's own origin, plus blob: and data:
// for workers, images and textures (glTF images, canvas exports). Nothing a file names can be
// fetched from anywhere else. The same text is in the <meta> of every page (checked by a test)
// and in the dev and preview servers' headers (vite.config.ts), which also forbid framing.
export const PAGE_CSP =
  "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' blob: data:; " +
  "worker-src 'self' blob: data:; connect-src 'self' blob: data:; font-src 'self' data:; media-src 'self' blob: data:; " +
  "object-src 'none'; base-uri 'none'; form-action 'none'";

/** What the servers send: the page policy, and no framing (frame-ancestors is ignored in a <meta>). */
export const SERVER_CSP = `${PAGE_CSP}; frame-ancestors 'none'`;
