// Property tests run from one fixed seed so that CI is repeatable; set FC_SEED to explore others
// (any failure prints its seed and path for fast-check to replay).
import fc from 'fast-check';

const seed = process.env.FC_SEED !== undefined ? Number(process.env.FC_SEED) : 20261214;
fc.configureGlobal({ seed, ...(fc.readConfigureGlobal() ?? {}) });
