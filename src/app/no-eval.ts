// Imported first by the page: zod compiles fast parsers with new Function unless told not to,
// and its probe for that shows as a violation under a Content-Security-Policy without 'unsafe-eval'.
// Schemas read this setting when they are created, so it must run before any schema module.
import { z } from 'zod';

z.config({ jitless: true });
