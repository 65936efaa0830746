"""Tasks by name: add one with a module here and a `conf/task/<name>.yaml`."""

from bezlab.envs.tasks.base import Task
from bezlab.envs.tasks.jump import JumpTask
from bezlab.envs.tasks.kick import KickTask
from bezlab.envs.tasks.walk import WalkTask

TASKS: dict[str, type[Task]] = {"walk": WalkTask, "kick": KickTask, "jump": JumpTask}

__all__ = ["TASKS", "JumpTask", "KickTask", "Task", "WalkTask"]
