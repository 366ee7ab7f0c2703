// The paper's numbers (Section 3 and 4). Units are centimetres and degrees.
export const SEGMENT_CM = 2; // control polyline segment length
export const CLUSTER_RADIUS_CM = 1; // generalized cylinder radius
export const MAX_STRANDS = 512; // strands at density 1
export const DEFAULT_DENSITY = 0.5; // density of a new cluster with no neighbours
export const DENSITY_STEP = 0.05; // per full density circle
export const TWIST_STEP_DEG = 15; // per twirl self-overlap
export const COMB_SEGMENT_PX = 30; // rho, comb stroke segment length
export const COLOUR_WHEEL_RADIUS_PX = 30; // no geometry within this -> colour wheel
export const LEVEL_START_RADIUS_PX = 2; // pressure level = mean pressure within this of the start
export const MAX_CONTROL_POINTS = 64; // 126 cm of hair: a sane upper bound for one cluster
export const MAX_COORDINATE_CM = 1000; // largest absolute coordinate anything may have (10 m)
export const MAX_CLUSTERS = 10_000; // clusters in one hairstyle
