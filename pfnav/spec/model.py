"""The experiment spec: a pydantic v2 model whose component fields are discriminated unions
built from the registry, so adding a component never touches this file."""

from __future__ import annotations

import functools
import math
from typing import Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    PositiveFloat,
    PositiveInt,
    ValidationError,
    create_model,
    field_validator,
)
from pydantic import model_validator as _model_validator

from pfnav.registry import load_components, load_only, spec_union
from pfnav.spec.errors import SpecError, describe_validation_error, format_path
from pfnav.spec.names import check_run_name, run_name_problem


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


# Bounds on the work one run may ask for (README, "Input limits"), so a typo cannot make a run take forever
# or exhaust memory. The largest paper config needs 2e4 steps.
MAX_STEPS = 10_000_000  # fixed steps t_final / dt of one integration
MAX_SAMPLES = 1_000_000  # recorded samples t_final / record_dt + 1 of one point (rows of its timeseries.csv)
MAX_SWEEP_POINTS = 1_000_000  # points of one sweep (the largest paper sweep has 200)
MAX_SWEEP_STEPS = 10_000_000_000  # points times steps of one sweep (a 4,000-point Ex1 sweep: 8e7)


class SimSpec(Strict):
    """Integration settings."""

    t_final: PositiveFloat = 10.0
    dt: PositiveFloat = 1e-3
    integrator: Literal["rk4", "solve_ivp"] = "rk4"
    engine: Literal["auto", "compiled", "numpy"] = Field(
        "auto", description="rk4's engine: compiled (jax, one program per chunk), numpy (the reference), or auto: "
                            "compiled when every component traces, else numpy (one warning line); "
                            "$PFNAV_ENGINE or --engine overrides")
    method: str = Field("RK45", description="solve_ivp method (integrator: solve_ivp only)")
    rtol: PositiveFloat = 1e-9
    atol: PositiveFloat = 1e-12
    record_dt: PositiveFloat | None = Field(None, description="sampling of the output; default: every step")
    seed: int = 0
    stop_at_goal: bool = False
    goal_speed_tolerance: PositiveFloat = 1e-2
    batch_size: PositiveInt | None = Field(
        None, description="sweep points integrated together as one batch; default: automatic (state size, memory)")

    @_model_validator(mode="after")
    def _steps(self):
        if self.dt > self.t_final:
            raise ValueError(f"dt ({self.dt}) must not exceed t_final ({self.t_final})")
        if self.record_dt is not None and self.record_dt < self.dt:
            raise ValueError(f"record_dt ({self.record_dt}) must be >= dt ({self.dt})")
        steps = self.t_final / self.dt
        if steps > MAX_STEPS:
            raise ValueError(f"t_final / dt = {self.t_final:g} / {self.dt:g} would take {steps:.3g} steps; at most "
                             f"{MAX_STEPS:,} are allowed (raise dt or lower t_final)")
        samples = self.t_final / (self.record_dt or self.dt) + 1
        if samples > MAX_SAMPLES:
            raise ValueError(f"t_final / record_dt would record {samples:.3g} samples per point; at most "
                             f"{MAX_SAMPLES:,} are allowed (raise record_dt)")
        return self


class ClaimReference(Strict):
    """The value a claim compares with, read from another run's metrics.json under the same output root."""

    run: str = Field(description="the other run's name, e.g. vector_potential/ex2_full (run it first)")
    metric: str | None = Field(None, description="dotted path in its metrics.json; default: the claim's metric")
    factor: float = Field(1.0, description="compare with factor * the other run's value")
    paired: bool = Field(False, description="sweeps (`over: rate | all | any`): compare each point with the "
                                            "other sweep's point of the same index and sweep parameters")

    _safe_run = field_validator("run")(check_run_name)  # read from inside --out only


class ClaimDistance(Strict):
    """Measure the Euclidean distance between ``metrics`` of this run and the same metrics of another run
    under the same output root (e.g. two runs' end points). On a sweep (``over`` set) the rows are paired by
    point index, and each pair must have the same sweep parameters (the same points of two configs)."""

    run: str = Field(description="the other run's name, e.g. vector_potential/ex2_ppc (run it first)")
    metrics: list[str] = Field(min_length=1, description="dotted paths in metrics.json (per point: in sweep.csv)")

    _safe_run = field_validator("run")(check_run_name)  # read from inside --out only


ClaimKind = Literal["paper", "check", "finding"]


class ClaimSpec(Strict):
    """A claim checked from the simulated data: ``metric op value`` (or ``op factor * other run's``).

    ``kind`` says what a pass means: ``paper`` — one of the paper's statements reproduced (threshold from the
    paper or physics); ``check`` — a sanity or construction property, not counted as reproduction;
    ``finding`` — a paper statement this reproduction does not reproduce, the measured behaviour pinned as a
    regression guard (``note`` says what was measured instead and why)."""

    kind: ClaimKind = Field(description="paper | check | finding: what a pass means")
    metric: str = Field(description="dotted path in metrics.json (per sweep point when `over` is set); with "
                                    "`distance_from`, the name of the distance it measures")
    op: Literal["ge", "le", "gt", "lt", "eq", "approx"]
    value: float | bool | None = None
    value_from: ClaimReference | None = None
    distance_from: ClaimDistance | None = Field(
        None, description="measure |metrics here - metrics in another run| instead of looking up `metric`")
    rel: float = 0.0
    abs: float = 0.0
    over: Literal["all", "any", "mean", "min", "max", "quantile", "rate"] | None = None
    q: float | None = Field(None, ge=0.0, le=1.0, description="over: quantile — which quantile of the points' "
                            "values (0.9: the 90th percentile; linear interpolation between points)")
    where: dict[str, float | bool | str] | None = Field(
        None, description="sweeps: only the points whose sweep parameters have these values "
        "(`{controller.terms[2].k: 3.0}`)")
    failed_points: Literal["fail", "pass", "exclude"] = Field(
        "fail", description="sweeps: what a point whose run failed counts as — `fail` (a non-success of a rate, "
        "no value for an aggregate: the claim fails), `pass` (a success; rate, all, any) or `exclude` (left out "
        "of the points counted)")
    min_rate: float | None = Field(None, ge=0.0, le=1.0, description="over: rate — lowest passing fraction")
    max_rate: float | None = Field(None, ge=0.0, le=1.0, description="over: rate — highest passing fraction")
    claim: str = Field(description="what is checked, in words")
    quote: str | None = Field(None, description="the paper's own sentence (required for paper and finding)")
    note: str | None = Field(None, description="finding: what was measured instead and why; check: why a check")
    figure: str | None = None

    @_model_validator(mode="after")
    def _one_value(self):
        if (self.value is None) == (self.value_from is None):
            raise ValueError("a claim needs exactly one of `value` and `value_from`")
        if self.distance_from is not None and (self.value_from is not None or self.op == "eq"):
            raise ValueError("`distance_from` measures a distance: compare it with a number `value` (ge, gt, le, "
                             "lt or approx), not with `value_from` or `eq`")
        if self.value_from is not None and self.value_from.paired and self.over not in ("rate", "all", "any"):
            raise ValueError("`value_from.paired` compares sweep points one by one: it needs `over: rate`, "
                             "`all` or `any`")
        if self.kind in ("paper", "finding") and not (self.quote or "").strip():
            raise ValueError(f"a `{self.kind}` claim needs `quote:`, the paper's own sentence")
        if self.kind == "finding" and not (self.note or "").strip():
            raise ValueError("a `finding` needs `note:`: what was measured instead of the paper's statement, and why")
        if (self.over == "quantile") != (self.q is not None):
            raise ValueError("`over: quantile` goes with `q:` (0.9 for the 90th percentile), and `q:` with it")
        if self.where is not None and self.over is None:
            raise ValueError("`where` selects sweep points: it needs `over:`")
        if self.failed_points != "fail" and self.over is None:
            raise ValueError("`failed_points` says how a sweep's failed points count: it needs `over:`")
        if self.failed_points == "pass" and self.over not in ("rate", "all", "any"):
            raise ValueError("`failed_points: pass` counts a failed point as a success: only with `over: rate`, "
                             "`all` or `any` (an aggregate has no value for it; use `exclude`)")
        has_bounds = self.min_rate is not None or self.max_rate is not None
        if (self.over == "rate") != has_bounds:
            raise ValueError("`over: rate` goes with `min_rate` and/or `max_rate` (fractions of sweep points)")
        if has_bounds and self.min_rate is not None and self.max_rate is not None and self.min_rate > self.max_rate:
            raise ValueError(f"min_rate ({self.min_rate}) exceeds max_rate ({self.max_rate})")
        return self


@functools.cache
def experiment_model(components: frozenset[tuple[str, str]] | None = None) -> type[BaseModel]:
    """The experiment model: its component fields are unions of every registered spec, or (``components``,
    ``(kind, name)`` pairs) of those only — a spec's model needs only the components it names."""
    if components is None:
        load_components()

    def union(kind: str):
        if components is None:
            return spec_union(kind)
        return spec_union(kind, frozenset(name for k, name in components if k == kind))

    from pfnav.sweep.expand import SweepSpec

    obstacle_model = create_model(
        "ObstacleSpec",
        __config__=ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False),
        name=(str | None, None),
        shape=(union("shape"), ...),
        motion=(union("motion"), Field({"type": "static"}, validate_default=True)),  # default -> StaticSpec
    )
    controller_model = create_model(
        "ControllerSpec",
        __config__=ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False),
        goal=(list[float], Field(default_factory=list, description="task-space goal")),
        goal_tolerance=(PositiveFloat, 1e-2),
        terms=(list[union("term")], Field(default_factory=list)),
    )
    return create_model(
        "ExperimentSpec",
        __base__=ExperimentBase,
        plant=(union("plant") | None, None),
        controller=(controller_model, Field(default_factory=controller_model)),
        obstacles=(list[obstacle_model], Field(default_factory=list)),
        constraints=(list[union("constraint")], Field(default_factory=list)),
        analysis=(union("analysis") | None, None),
        sweep=(SweepSpec | None, None),
        figures=(list[union("figure")], Field(default_factory=list)),
    )


def named_components(data: Any) -> frozenset[tuple[str, str]] | None:
    """The ``(kind, name)`` of every component a spec mapping names, or None when a component entry is not
    a mapping with a string ``type`` (the full model then gives the error, listing every registered type)."""
    if not isinstance(data, dict):
        return None
    controller = data.get("controller") or {}
    if not isinstance(controller, dict):
        return None
    entries = [("plant", data.get("plant")), ("analysis", data.get("analysis"))]
    for kind, key, owner in (("term", "terms", controller), ("constraint", "constraints", data),
                             ("figure", "figures", data), ("obstacle", "obstacles", data)):
        items = owner.get(key) or []
        if not isinstance(items, list):
            return None
        entries += [(kind, item) for item in items]
    found = {("motion", "static")}  # the default motion
    for kind, entry in entries:
        if entry is None and kind in ("plant", "analysis"):
            continue
        if kind == "obstacle":
            if not isinstance(entry, dict):
                return None
            pairs = [("shape", entry.get("shape")), *([("motion", entry["motion"])] if "motion" in entry else [])]
        else:
            pairs = [(kind, entry)]
        for component_kind, component in pairs:
            if not isinstance(component, dict) or not isinstance(component.get("type"), str):
                return None
            found.add((component_kind, component["type"]))
    return frozenset(found)


def model_for(data: Any) -> type[BaseModel]:
    """The experiment model for a spec mapping: of the components it names when they are all known (their
    modules alone are imported), else of every registered component."""
    components = named_components(data)
    if components is not None and load_only(set(components)):
        return experiment_model(components)
    return experiment_model()


class ExperimentBase(Strict):
    """Fields and cross-field checks common to every experiment spec."""

    name: str = Field(description="the run directory under --out: a relative path of safe segments")
    paper: str | None = None
    description: str = ""
    extends: str | None = None
    plugins: list[str] = Field(default_factory=list, description="plugins this spec needs (names of enabled "
                               "plugins: `pfnav --plugins` or an installed entry point); a spec never imports one")
    initial: dict[str, float] = Field(default_factory=dict)
    sim: SimSpec = Field(default_factory=SimSpec)
    expect: list[ClaimSpec] = Field(default_factory=list)

    @field_validator("name")
    @classmethod
    def _safe_name(cls, name: str) -> str:
        problem = run_name_problem(name)
        if problem:  # the default name comes from the file name, so say how to choose another
            raise ValueError(f"{problem}; set `name:` in the spec or pass --set name=...")
        return name

    @field_validator("paper")
    @classmethod
    def _safe_paper(cls, paper: str | None) -> str | None:
        return None if paper is None else check_run_name(paper)  # figures are copied to OUT/<paper>/figures

    @_model_validator(mode="after")
    def _consistent(self):
        self._check_sweep_size()
        self._check_figure_sweep_paths()
        plant = getattr(self, "plant", None)
        analysis = getattr(self, "analysis", None)
        if plant is None and analysis is None:
            raise ValueError("a spec needs a `plant` (time simulation) or an `analysis`")
        if plant is None:
            return self
        built = plant.build()
        names = built.state_names  # the built plant's: a plant's states may depend on its spec (N segments)
        unknown = sorted(set(self.initial) - set(names))
        if unknown:
            raise ValueError(f"`initial` names unknown states {unknown}; the plant's states are {list(names)}")
        goal = self.controller.goal
        if goal and len(goal) != len(built.task_names):
            raise ValueError(
                f"`controller.goal` has {len(goal)} coordinates; the plant's task space is {list(built.task_names)}"
            )
        self._check_velocity_conflicts()
        self._check_obstacle_placement(built, goal)
        self._check_figure_columns(built)
        return self

    def _check_sweep_size(self) -> None:
        """A sweep's points and total steps are bounded, so a short file cannot ask for endless work."""
        sweep = getattr(self, "sweep", None)
        if sweep is None:
            return
        points = math.prod(len(v) for v in sweep.grid.values())
        points *= len(next(iter(sweep.zip.values()))) if sweep.zip else 1
        points *= sweep.random.n if sweep.random else 1
        if points > MAX_SWEEP_POINTS:
            raise ValueError(f"`sweep` has {points:,} points; at most {MAX_SWEEP_POINTS:,} are allowed")
        steps = points * self.sim.t_final / self.sim.dt
        if steps > MAX_SWEEP_STEPS:
            raise ValueError(f"`sweep` of {points:,} points of {self.sim.t_final / self.sim.dt:.3g} steps each "
                             f"would take {steps:.3g} steps; at most {MAX_SWEEP_STEPS:.0e} are allowed")

    def _check_figure_sweep_paths(self) -> None:
        """A sweep figure's axes (``sweep_metric``'s x and y) are parameters of this spec's sweep."""
        sweep = getattr(self, "sweep", None)
        for index, figure in enumerate(getattr(self, "figures", [])):
            wanted = getattr(figure, "sweep_paths_read", lambda: [])()
            if wanted and sweep is None:
                raise ValueError(f"figures[{index}] ({figure.id}) draws against swept parameters, but the spec has "
                                 "no `sweep:`")
            unknown = [p for p in wanted if p not in sweep.paths]
            if unknown:
                import difflib

                close = difflib.get_close_matches(unknown[0], sweep.paths, n=1)
                hint = f"; did you mean {close[0]!r}?" if close else ""
                raise ValueError(f"figures[{index}] ({figure.id}) draws against {unknown[0]!r}, which the sweep "
                                 f"does not vary (it varies {', '.join(sweep.paths)}){hint}")

    def _check_figure_columns(self, plant) -> None:
        """A figure may only draw columns the run writes: t, the plant's states and outputs, u and u_<term>."""
        written = ["t", *plant.state_names, *plant.output_names]
        for index, figure in enumerate(getattr(self, "figures", [])):
            unknown = sorted(c for c in figure.columns_read() if c not in written and not c.startswith("u"))
            if unknown:
                raise ValueError(f"figures[{index}] ({figure.id}) draws columns {unknown} that the run never "
                                 f"writes; its timeseries.csv has t, {', '.join(written[1:])}, u and u_<term>")

    def _check_velocity_conflicts(self) -> None:
        has_position_ppc = any(c.type == "position_bound" and c.ppc is not None for c in self.constraints)
        for index, constraint in enumerate(self.constraints):
            conflicts = getattr(constraint, "conflicts_with_position_ppc", None)
            if has_position_ppc and constraint.ppc is not None and conflicts and conflicts():
                raise ValueError(
                    f"constraints[{index}] (velocity PPC, bound {constraint.bound}, side {constraint.side}) "
                    "conflicts with the position PPC: eq 14 requires q'_i e_ni <= 0 on the velocity boundary, "
                    "i.e. the velocity PPC must point toward zero velocity (a lower bound must be <= 0, an "
                    "upper bound >= 0)"
                )

    def _check_obstacle_placement(self, plant, goal) -> None:
        if not self.obstacles:
            return
        state = np.array([[self.initial.get(n, 0.0) for n in plant.state_names]])
        start = plant.task_position(state)
        for index, obstacle in enumerate(self.obstacles):
            label = obstacle.name or f"obstacles[{index}]"
            offset = obstacle.motion.offset(0.0)
            if start.shape[1] == 2 and obstacle.shape.signed_distance(start - offset)[0] < 0:
                raise ValueError(f"the start {start[0].tolist()} lies inside obstacle {label!r}")
            if goal and len(goal) == 2 and obstacle.shape.signed_distance(np.array([goal]) - offset)[0] < 0:
                raise ValueError(f"the goal {list(goal)} lies inside obstacle {label!r}")


def non_finite_problem(data: Any, loc: tuple = ()) -> str | None:
    """The first NaN in the spec data (a NaN is never a valid value) or the first infinity among sweep values
    (a swept field is a parameter, and parameters are finite), as a sentence naming its field path."""
    stack = [(data, loc)]
    while stack:
        node, where = stack.pop()
        if isinstance(node, float) and not math.isfinite(node):
            if math.isnan(node):
                return f"field `{format_path(where)}`: expected a number, got .nan (NaN is never a valid value)"
            if where[:1] == ("sweep",):
                return f"field `{format_path(where)}`: expected a finite number, got {node} (sweep values are finite)"
        elif isinstance(node, dict):
            stack.extend((value, (*where, key)) for key, value in reversed(node.items()))
        elif isinstance(node, list):
            stack.extend((value, (*where, i)) for i, value in reversed(list(enumerate(node))))
    return None


def validate_spec(data: dict, source: str) -> Any:
    """Validate a resolved spec mapping; bad input becomes one :class:`SpecError` paragraph."""
    problem = non_finite_problem(data)
    if problem:
        raise SpecError(source, "invalid experiment spec: " + problem)
    check_required_plugins(data, source)
    from pfnav.obstacles.generated import apply_footprint, expand_generated, has_generated

    if has_generated(data):
        data = expand_generated(data, source, lambda rest: _points_to_keep_clear(rest, source))
    if isinstance(data, dict) and "robot" in data:
        data = apply_footprint(data, source)
    model = model_for(data)
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise SpecError(source, "invalid experiment spec: " + describe_validation_error(exc, data, model)) from None


class _Placed:
    """A given obstacle where it is at t = 0 (what generated obstacles keep clear of)."""

    def __init__(self, obstacle):
        self.shape, self.offset = obstacle.shape, obstacle.motion.offset(0.0)

    def signed_distance(self, points):
        return self.shape.signed_distance(points - self.offset)


def _points_to_keep_clear(data: dict, source: str) -> tuple[list, list]:
    """The start and goal (task space, planar) of the spec without its generated obstacles, and its given
    obstacles at t = 0: validating it first reports the rest of the spec's errors as usual."""
    spec = validate_spec(data, source)
    points = []
    if spec.plant is not None:
        plant = spec.plant.build()
        if len(plant.task_names) != 2:
            raise SpecError(source, f"field `obstacles`: generated obstacles lie in the plane, and the plant's task "
                                    f"space is {list(plant.task_names)}")
        state = np.array([[spec.initial.get(n, 0.0) for n in plant.state_names]])
        points.append(plant.task_position(state)[0])
    if len(spec.controller.goal) == 2:
        points.append(np.asarray(spec.controller.goal, dtype=float))
    return points, [_Placed(o) for o in spec.obstacles]


def check_required_plugins(data: Any, source: str) -> None:
    """A spec's ``plugins:`` must all be enabled already: pfnav never imports a module because a spec says so
    (a shared spec runs no code of its author's); a missing one is bad input saying how to enable it."""
    from pfnav import plugins

    required = data.get("plugins") if isinstance(data, dict) else None
    if required is None:
        return
    if not isinstance(required, list) or not all(isinstance(name, str) for name in required):
        raise SpecError(source, f"field `plugins`: expected a list of plugin names, got {required!r}")
    absent = plugins.missing(required)
    if absent:
        known = ", ".join(p.name for p in plugins.enabled()) or "none"
        raise SpecError(source, f"field `plugins`: the spec requires plugin {absent[0]!r}, which is not enabled "
                                f"(enabled plugins: {known}); {plugins.how_to_enable(absent[0])}")


def spec_to_dict(spec: BaseModel) -> dict:
    """The fully resolved spec as plain data (for config.yaml and the spec hash)."""
    return spec.model_dump(mode="json", exclude_none=False)
