// The run count of a property test: its own default, or FC_RUNS from the environment.
export const runs = (n: number): number => {
  const env = Number(process.env.FC_RUNS);
  return Number.isInteger(env) && env > 0 ? env : n;
};
