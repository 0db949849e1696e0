"""Runs a tool as a user does (tools/NAME.py ARGS, through its #! line) and captures its output."""
import os
import subprocess

from conftest import TOOLS


def run_tool(name, *args, cwd=None):
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([os.path.join(TOOLS, name), *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, env=env, timeout=120)
