"""Type stubs for the fuzzygait module (python/fuzzygait_python.cpp)."""
from typing import List, Optional

import numpy as np
import numpy.typing as npt

class Error(ValueError):
    """A problem with an argument or a file: the library's message, file:line:column: what was expected."""

class Walk:
    """A finished walk: its frames as numpy arrays and its files' text."""
    @property
    def fps(self) -> float: ...
    @property
    def steps_taken(self) -> int: ...
    @property
    def step_m(self) -> float: ...
    @property
    def tempo(self) -> float: ...
    @property
    def speed(self) -> float: ...
    @property
    def time(self) -> npt.NDArray[np.float64]: ...  # (frames,)
    @property
    def root(self) -> npt.NDArray[np.float64]: ...  # (frames, 2)
    @property
    def angles(self) -> npt.NDArray[np.float64]: ...  # (frames, 8): L hip, knee, ankle, ball, then R
    @property
    def points(self) -> npt.NDArray[np.float64]: ...  # (frames, 2, 6, 2)
    @property
    def points3d(self) -> npt.NDArray[np.float64]: ...  # (frames, 22, 3)
    @property
    def contacts(self) -> npt.NDArray[np.bool_]: ...  # (frames, 2)
    def motion_csv(self) -> str: ...
    def motion3d_csv(self) -> str: ...
    def bvh(self) -> str: ...
    def metrics_json(self) -> str: ...

class Crowd:
    """Many characters stepped together, each bit for bit as it walks alone; the pose arrays are views."""
    def __init__(self, count: int, terrain: str = "flat", controllers: str = "default",
                 heights: List[float] = [1.75], speed: Optional[float] = None, fps: float = 60.0,
                 random_starts: bool = False, body3d: bool = False) -> None: ...
    def step_frame(self) -> None: ...
    def step_frames(self, frames: int) -> None: ...
    def __len__(self) -> int: ...
    @property
    def time(self) -> float: ...
    @property
    def angles(self) -> npt.NDArray[np.float64]: ...  # (characters, 9)
    @property
    def positions(self) -> npt.NDArray[np.float64]: ...  # (characters, 13, 2)
    @property
    def contacts(self) -> npt.NDArray[np.uint8]: ...  # (characters,)
    @property
    def rotations3d(self) -> npt.NDArray[np.float64]: ...  # (characters, 20, 4): x, y, z, w; needs body3d
    @property
    def roots3d(self) -> npt.NDArray[np.float64]: ...  # (characters, 3); needs body3d
    @property
    def points3d(self) -> npt.NDArray[np.float64]: ...  # (characters, 22, 3); needs body3d

def walk(terrain: str = "flat", scene: Optional[str] = None, controllers: str = "default",
         height: Optional[float] = None, speed: Optional[float] = None, step: Optional[float] = None,
         tempo: Optional[float] = None, steps: int = 12, fps: float = 60.0) -> Walk: ...
def point_names_3d() -> List[str]: ...
def joint_names_3d() -> List[str]: ...
def check_controller_set(name: str) -> None: ...
