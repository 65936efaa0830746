"""Human motion capture onto Bez: `core.retarget` (the method, step by step in the docstring of `core`),
`cli` (`bezlab-retarget`), the human sources (`sources`: DeepMimic JSON and BVH), and the passes
`core` runs (`human`, `feet`, `build`, `ik`, `geometry`; `options` holds their knobs)."""
