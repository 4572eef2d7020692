"""The Gymnasium environment ``TetherLibration-v0`` and what it is built from.

* :mod:`.config` -- :class:`EnvConfig`, every kwarg validated once and every derived number;
* :mod:`.spaces`, :mod:`.rewards` -- the observation/action codec and the named reward terms;
* :mod:`.libration` -- :class:`TetherLibrationEnv` (its docstring is the environment's documentation);
* :mod:`.vector` -- the batched copies (Gymnasium ``VectorEnv`` and an SB3 ``VecEnv``);
* :mod:`.render`, :mod:`.kwargs` (env kwargs from the command line), :mod:`.cache` (the numba cache);
* :mod:`.registration` -- :data:`ENV_ID` and its registration.
"""
from __future__ import annotations

from .cache import prebuild_cache
from .config import EnvConfig
from .kwargs import parse_env_kwargs
from .libration import TetherLibrationEnv, end_reason, make_env, step_info
from .registration import ENV_ID, register
from .spaces import Codec
from .vector import TetherLibrationVectorEnv, make_sb3_vec

register()

__all__ = ["ENV_ID", "Codec", "EnvConfig", "TetherLibrationEnv", "TetherLibrationVectorEnv", "end_reason",
           "make_env", "make_sb3_vec", "parse_env_kwargs", "prebuild_cache", "register", "step_info"]
