"""Human motion capture onto Bez: `core.retarget` (the method, step by step in the docstring of `core`),
`cli` (what `bezlab-retarget` runs; `bezlab.cli.retarget_main` reads its key=value arguments), the
human sources (`sources`: DeepMimic JSON and BVH), and the passes `core` runs (`human`, `feet`,
`build`, `ik`, `geometry`; `options` holds their knobs)."""
