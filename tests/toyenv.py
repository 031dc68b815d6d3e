"""The tests' toy env: ``envs.toy.ToyEnv`` (imported here for the subprocess scripts, which
put this directory on sys.path)."""
from envs.toy import ToyEnv  # noqa: F401
