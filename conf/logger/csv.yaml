backend: csv            # csv | tensorboard | wandb (TorchRL loggers)
project: bezlab         # W&B project
