// Imported first by the page: zod set up jitless before any schema module (core/math/schema.ts
// does it for the schemas themselves, whichever chunk they land in).
import '../core/math/schema.ts';
