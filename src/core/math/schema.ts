// zod as every file schema here uses it, set up before any schema is made: jitless, so that zod
// never compiles parsers with new Function (its probe for that is a violation under the page's
// Content-Security-Policy without 'unsafe-eval', whichever chunk a bundler puts the schemas in).
import { z } from 'zod';

z.config({ jitless: true });

export { z };
