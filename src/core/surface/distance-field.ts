// Placeholder interface; the foundation work fills in the builder.
export interface DistanceField {
  /** Signed distance in cm (negative inside the surface) at a world point, trilinear. */
  distance(x: number, y: number, z: number): number;
  /** Writes the unit gradient (pointing away from the surface) into out, returns the distance. */
  gradient(x: number, y: number, z: number, out: Float64Array | number[]): number;
}
