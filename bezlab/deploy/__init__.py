"""From a trained policy to the robot: `export` writes the policy as ONNX with a JSON description
(`bezlab-export`, whose command line is `bezlab.cli.export_main`); `robot_runner.py` runs that file
on the robot's computer with numpy and onnxruntime only (it imports nothing from bezlab: copy it
there on its own, see docs/onboard.md)."""
