backend: tensorboard    # needs the `tensorboard` package
project: bezlab
