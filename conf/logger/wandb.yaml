backend: wandb          # needs the `wandb` package; offline unless WANDB_MODE says otherwise
project: bezlab
