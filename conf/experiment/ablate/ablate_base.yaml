# @package _global_
# Base of the observation-ablation sweep: the default walk (task=walk), all terms on.
#   bezlab-train -m '+experiment/ablate=glob(*,exclude=ablate_base)'   then   bezlab-report path=multirun/<date>/<time>
experiment:
  name: ablate_base
  parent: null
  init_from_parent: false
  change: "all observation terms"
  note: ""
  claim: ""
  changes: []
