"""Networks: the actor and critic as TorchRL modules (`models`) and the running observation
normaliser they share (`normalization.RunningNorm`), which also normalises the AMP
discriminator's input (`bezlab.objectives.amp`)."""
