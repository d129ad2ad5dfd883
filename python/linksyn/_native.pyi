"""Type stubs of the compiled half of the linksyn package (``linksyn._native``)."""

from os import PathLike
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

from ._results import Results

__version__: str

class Problem:
    """A synthesis problem, read and validated exactly as ``linksyn`` reads a problem file."""

    @staticmethod
    def from_toml(path: Union[str, PathLike[str]]) -> "Problem": ...
    @staticmethod
    def from_str(text: str, name: str = "<string>") -> "Problem": ...
    @staticmethod
    def from_dict(data: Dict[str, Any], name: str = "<dict>") -> "Problem": ...
    def to_dict(self) -> Dict[str, Any]: ...
    @property
    def name(self) -> str: ...
    @property
    def units(self) -> str: ...
    @property
    def precision_positions(self) -> int: ...
    @property
    def seed(self) -> int: ...
    @property
    def file(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def warnings(self) -> List[str]: ...
    @property
    def allowed_space(self) -> Optional[List[Tuple[float, float]]]: ...
    @property
    def guided_positions(self) -> List[Tuple[str, List[Tuple[float, float]]]]: ...
    def topologies(self, limit: Optional[int] = None) -> List[Dict[str, Any]]: ...
    def decompose(self, limit: Optional[int] = None) -> List[Dict[str, Any]]: ...
    def synth(
        self,
        seed: Optional[int] = None,
        jobs: Optional[int] = None,
        limit: Optional[int] = None,
        out: Optional[Union[str, PathLike[str]]] = None,
        progress: bool = True,
    ) -> Results: ...

def atlas(
    dof: int,
    links: int,
    *,
    planar: bool = False,
    fractionated: bool = False,
    prismatic: int = 0,
) -> Dict[str, Any]: ...
def simulate_json(
    results_json: str,
    alternative: int,
    solution: int,
    polygon: Optional[Sequence[Tuple[float, float]]] = None,
    delta_deg: Optional[float] = None,
) -> Dict[str, Any]: ...
