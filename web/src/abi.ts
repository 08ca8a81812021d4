// The flat-buffer ABI of the wasm module, mirrored from
// crates/messypile-wasm/src/abi.rs (the Node tests check the module's
// ABI version, so a drift fails loudly).

/** Version of the buffer ABI this package speaks. */
export const ABI_VERSION = 4;

/** f64s per input item: x, z, yaw, min.xyz, max.xyz, mass. */
export const ITEM_STRIDE = 10;
/** f64s per pose: position.xyz, rotation.xyzw. */
export const POSE_STRIDE = 7;
/** f64s per item detail: com.xz, support, friction (1 past friction, 2 unbalanced), p0.xyz, p1.xyz, p2.xyz. */
export const DETAIL_STRIDE = 13;
/** f64s per contact: item, below (−1 table), point.xyz, force. */
export const CONTACT_STRIDE = 6;
/** f64s per item measure: penetration, belowTable, drop, tilt. */
export const MEASURE_STRIDE = 4;
/** f64s of the check summary. */
export const SUMMARY_LEN = 8;
/** f64s of the layout report. */
export const REPORT_LEN = 14;
/** f64s of the arrangement parameters. */
export const PARAMS_LEN = 16;

/** Error kinds; code = 1 + index. */
export const ERROR_KINDS = [
  'non_finite',
  'out_of_range',
  'inverted_box',
  'zero_extent',
  'duplicate_id',
  'too_many_items',
  'syntax',
  'input_too_large',
  'too_deep',
  'wrong_type',
  'missing_field',
  'unknown_field',
  'conflicting_fields',
  'invalid_value',
] as const;

/** The raw exports of the module. */
export interface Exports {
  memory: WebAssembly.Memory;
  mp_abi_version(): number;
  mp_items_buffer(count: number): number;
  mp_ids_buffer(bytes: number): number;
  mp_poses_buffer(count: number): number;
  mp_params_ptr(): number;
  mp_layout(count: number, mode: number, friction: number, maxIterations: number): number;
  mp_layout_from(count: number, mode: number, friction: number, maxIterations: number): number;
  mp_poses_ptr(): number;
  mp_details_ptr(): number;
  mp_contacts_ptr(): number;
  mp_contacts_len(): number;
  mp_report_ptr(): number;
  mp_check(count: number): number;
  mp_measures_ptr(): number;
  mp_summary_ptr(): number;
  mp_arrange(kind: number, count: number): number;
  mp_scene(family: number, count: number, seed: number): number;
  mp_items_ptr(): number;
  mp_items_len(): number;
  mp_ids_ptr(): number;
  mp_ids_len(): number;
  mp_error_ptr(): number;
  mp_error_len(): number;
}
