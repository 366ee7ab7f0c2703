// Property tests run from one fixed seed so that CI is repeatable. FC_SEED explores other seeds and
// FC_RUNS sets every property test's run count (see runs() in fc-runs.ts); a failure prints its
// seed and path for fast-check to replay.
import fc from 'fast-check';

const seed = process.env.FC_SEED !== undefined ? Number(process.env.FC_SEED) : 20261214;
fc.configureGlobal({ ...(fc.readConfigureGlobal() ?? {}), seed });
