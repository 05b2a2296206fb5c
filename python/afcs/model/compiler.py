"""Compile a vehicle's JSBSim XML into CasADi expressions.

The compiler reads the same files JSBSim loads (the aircraft file, its
``<system>`` files, aerodynamics, external reactions, mass balance) and builds
every property the model computes as an ``SX`` expression of

* the rigid-body state (see :data:`RIGID_STATES`),
* the states of dynamic system components (lags, actuators, integrators,
  filters), one per component, named by its output property,
* free variables: properties the model reads but does not compute (commands,
  failure channels, declared parameters, wind, mass), each an input or a
  parameter.

Internally every property is in JSBSim's own unit, with JSBSim's constants,
so that the numbers equal JSBSim's to round-off (:func:`afcs.model.check`);
the Python-facing functions are SI (:mod:`afcs.model.units`). What the
compiler does not understand raises :class:`CompileError` naming the element,
file and line: it never substitutes a zero.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import casadi as ca

from ..root import jsbsim_root
from ..units import FT
from . import planet
from .errors import CompileError
from .expressions import FPS_TO_KTS, KTS_TO_FPS, convert, function_expr, normalize_property, signed_property, table_expr
from .units import si_scale
from .xmlsource import parse

INCH_TO_FT = 1.0 / 12.0
SLUG_PER_LB = 1.0 / 32.174049   # JSBSim's lbtoslug

#: Rigid-body states, SI: geodetic latitude and longitude (rad), geodetic
#: height (m), body velocity relative to the Earth (m/s), Euler angles of the
#: body relative to the local NED frame (rad), body rates relative to the
#: Earth (rad/s) -- JSBSim's ``velocities/p-rad_sec``.
RIGID_STATES = ("lat", "lon", "h", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r")
RIGID_UNITS = ("rad", "rad", "m", "m/s", "m/s", "m/s", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s")

#: Properties JSBSim's FGFCS creates for pilot commands; free if nothing sets them.
STANDARD_COMMANDS = re.compile(
    r"^fcs/(aileron|elevator|rudder|flap|speedbrake|spoiler|pitch-trim|roll-trim|yaw-trim|"
    r"throttle|mixture|advance|feather|left-brake|right-brake|center-brake|steer)-cmd-norm(\[\d+\])?$")

#: Top-level elements of an aircraft file and what the compiler does with them.
_IGNORED = {"fileheader", "input", "output", "documentation"}


@dataclass(frozen=True)
class Variable:
    """A named quantity of a compiled model.

    Attributes
    ----------
    name : str
        Rigid-state name or JSBSim property path.
    kind : str
        ``"state"``, ``"free"`` (an input or parameter) or ``"output"``.
    unit : str
        SI unit of the value in the Python API.
    scale : float
        SI value = native (JSBSim) value * `scale`.
    default : float
        Default value, SI.
    lower, upper : float or None
        Declared range, SI.
    role : str
        For free variables: ``"failure"``, ``"command"``, ``"parameter"``,
        ``"mass"``, ``"wind"`` or ``"environment"``.
    source : str
        Where it is defined (file:line) or ``"JSBSim"``.
    """

    name: str
    kind: str
    unit: str
    scale: float
    default: float = 0.0
    lower: float | None = None
    upper: float | None = None
    role: str = "parameter"
    source: str = "JSBSim"


#: Forces, moments and accelerations the equivalence check compares.
_CHECKED = ("f_aero", "m_aero", "f_ext", "m_ext", "uvw_dot_fps2", "pqr_dot")


@dataclass
class _Dynamic:
    """One dynamic system component: its state, output and derivative."""

    name: str           # output property
    node: object
    state: ca.SX        # native
    output: ca.SX       # symbol standing for the output
    out_expr: object    # thunk -> g(state)
    deriv: object       # thunk -> d state / dt (native per s)
    steady: object = None  # thunk -> the state at equilibrium, if known in closed form


def mk_property_name(name):
    """JSBSim's property name of a component called `name` (lower case, '-')."""
    return re.sub(r"\s+", "-", name.strip().lower())


def aircraft_file(vehicle, root=None):
    """Path of the aircraft file of `vehicle` under the JSBSim root."""
    root = Path(root) if root else jsbsim_root()
    path = root / "aircraft" / vehicle / f"{vehicle}.xml"
    if not path.is_file():
        raise CompileError(f"no aircraft file {path}")
    return path


class Compiler:
    """Builds the expressions of one vehicle (used by :func:`afcs.model.load`).

    Parameters
    ----------
    vehicle : str
        Model name under ``aircraft/``.
    root : path, optional
        JSBSim root; the package's by default.
    bare : bool
        Leave out systems marked ``role="flight-control"`` on their root
        element (on-board control laws): the airframe with its actuators,
        commanded directly.
    dt : float
        Value of ``simulation/dt`` where a system reads it, s.
    """

    def __init__(self, vehicle, root=None, bare=False, dt=1.0 / 120.0):
        self.vehicle, self.bare, self.dt = vehicle, bare, dt
        self.root = Path(root) if root else jsbsim_root()
        self.path = aircraft_file(vehicle, self.root)
        self.defs = {}          # property -> thunk
        self.cache = {}         # property -> SX
        self.resolving = []     # stack, for loop detection
        self.declared = {}      # property -> (default native, min, max, role, node)
        self.free = {}          # property -> SX symbol
        self.free_info = {}     # property -> Variable
        self.dynamics: list[_Dynamic] = []
        self.contacts = []      # structural locations (in) of ground contacts
        self.excluded = []      # what the compiled model leaves out, for docs
        self.systems = []       # (name, file, role)
        self.bare_outputs = set()  # outputs of flight-control systems left out (bare)
        self._rigid()
        self._compile_file()
        self._finish()

    # ----------------------------------------------------------------- states
    def _rigid(self):
        self.x = {n: ca.SX.sym(n) for n in RIGID_STATES}
        self.h_ft = self.x["h"] / FT
        self.uvw = ca.vertcat(self.x["u"], self.x["v"], self.x["w"]) / FT
        self.pqr = ca.vertcat(self.x["p"], self.x["q"], self.x["r"])

    # -------------------------------------------------------------- resolving
    def get(self, name, node=None):
        """Expression (native units) of property `name`, read by `node`."""
        name = normalize_property(name)
        if name in self.cache:
            return self.cache[name]
        if name in self.resolving:
            chain = " -> ".join(self.resolving[self.resolving.index(name):] + [name])
            raise CompileError(f"algebraic loop: {chain}", node)
        self.resolving.append(name)
        try:
            if name in self.defs:
                value = self.defs[name]()
            elif name in self.free:
                value = self.free[name]
            elif name in self.builtins:
                value = self.builtins[name]()
            elif name in self.declared or STANDARD_COMMANDS.match(name) or name in self.bare_outputs:
                # a failure channel too must be declared (a systems file's <property>): a misspelt
                # failures/... name is an error, as in JSBSim, not a free parameter at 0
                value = self._free(name)
            else:
                raise CompileError(
                    f"property {name!r} is read here, but no element defines it and it is not "
                    "a JSBSim property the CasADi compiler knows", node)
        finally:
            self.resolving.pop()
        self.cache[name] = value
        return value

    def _free(self, name, default=None, role=None, source="JSBSim", lower=None, upper=None):
        if name in self.free:
            return self.free[name]
        scale, unit = si_scale(name)
        if name in self.declared:
            d, lo, hi, r, node = self.declared[name]
            default = d if default is None else default
            lower = lo if lower is None else lower
            upper = hi if upper is None else upper
            role = role or r
            source = f"{node.file}:{node.line}"
        if role is None:
            role = "failure" if name.startswith("failures/") else (
                "command" if STANDARD_COMMANDS.match(name) else "parameter")
        sym = ca.SX.sym(name)
        self.free[name] = sym
        self.free_info[name] = Variable(
            name, "free", unit, scale, (default or 0.0) * scale,
            None if lower is None else lower * scale, None if upper is None else upper * scale,
            role, source)
        return sym

    def define(self, name, thunk, node):
        name = normalize_property(name)
        if name in self.defs:
            raise CompileError(f"property {name!r} is defined twice", node)
        self.defs[name] = thunk

    def value_of(self, node, text=None):
        """A number or a (signed) property in `node`'s text."""
        return signed_property(node.text if text is None else text, self.get, node)

    # ------------------------------------------------------------------ files
    def _find(self, fname, node, subdir="systems"):
        cands = []
        for base in (self.path.parent, self.path.parent / "Systems", self.root / subdir):
            for f in (fname, fname + ".xml"):
                cands.append(base / f)
        for c in cands:
            if c.is_file():
                return c
        raise CompileError(f"file {fname!r} not found (looked in the aircraft folder and {subdir}/)", node)

    def _maybe_include(self, node, subdir="systems"):
        if node.get("file"):
            inc = parse(self._find(node.get("file"), node, subdir))
            return inc
        return node

    def _compile_file(self):
        top = parse(self.path)
        if top.tag != "fdm_config":
            raise CompileError("not a JSBSim aircraft file (root must be <fdm_config>)", top)
        order = {"metrics": 0, "mass_balance": 1}
        known = {"metrics", "mass_balance", "ground_reactions", "propulsion", "system", "autopilot",
                 "flight_control", "aerodynamics", "external_reactions", "buoyant_forces"}
        for child in top:
            if child.tag not in known and child.tag not in _IGNORED:
                raise CompileError(f"element <{child.tag}> is not supported by the CasADi compiler", child)
        for child in sorted(top.children, key=lambda c: order.get(c.tag, 2)):
            tag = child.tag
            if tag == "metrics":
                self._metrics(child)
            elif tag == "mass_balance":
                self._mass_balance(child)
            elif tag == "ground_reactions":
                self._ground(child)
            elif tag == "propulsion":
                self._propulsion(self._maybe_include(child, "engine"))
            elif tag in ("system", "autopilot", "flight_control"):
                self._system(self._maybe_include(child))
            elif tag == "aerodynamics":
                self._aerodynamics(self._maybe_include(child, "aircraft"))
            elif tag == "external_reactions":
                self._external(child)
            elif tag == "buoyant_forces":
                if child.children:
                    raise CompileError("<buoyant_forces> is not supported by the CasADi compiler", child)
        if not hasattr(self, "mass"):
            raise CompileError("aircraft file without <mass_balance>", top)

    # ---------------------------------------------------------------- metrics
    def _location(self, node, what):
        if node is None:
            return (0.0, 0.0, 0.0)
        unit = node.get("unit", "IN")
        out = []
        for axis in "xyz":
            c = node.find(axis)
            out.append(convert(c.value(), unit, "IN", c) if c is not None else 0.0)
        return tuple(out)

    def _metrics(self, node):
        vals = {"wingarea": 0.0, "wingspan": 0.0, "chord": 0.0}
        target = {"wingarea": "FT2", "wingspan": "FT", "chord": "FT", "htailarea": "FT2",
                  "htailarm": "FT", "vtailarea": "FT2", "vtailarm": "FT", "wing_incidence": "RAD"}
        self.locations = {"AERORP": (0.0, 0.0, 0.0), "EYEPOINT": (0.0, 0.0, 0.0), "VRP": (0.0, 0.0, 0.0)}
        for c in node:
            if c.tag == "location":
                self.locations[c.get("name")] = self._location(c, c.get("name"))
            elif c.tag in target:
                vals[c.tag] = convert(c.value(), c.get("unit"), target[c.tag], c)
            else:
                raise CompileError(f"metrics element <{c.tag}> is not supported", c)
        self.metrics = vals
        b = self.builtins_metrics = {
            "metrics/Sw-sqft": vals["wingarea"], "metrics/bw-ft": vals["wingspan"],
            "metrics/cbarw-ft": vals["chord"], "metrics/Sh-sqft": vals.get("htailarea", 0.0),
            "metrics/Sv-sqft": vals.get("vtailarea", 0.0), "metrics/lh-ft": vals.get("htailarm", 0.0),
            "metrics/lv-ft": vals.get("vtailarm", 0.0), "metrics/iw-rad": vals.get("wing_incidence", 0.0),
        }
        rp = self.locations["AERORP"]
        for i, a in enumerate("xyz"):
            b[f"metrics/aero-rp-{a}-in"] = rp[i]
        for i, a in enumerate("xyz"):
            b[f"metrics/eyepoint-{a}-in"] = self.locations["EYEPOINT"][i]
            b[f"metrics/visualrefpoint-{a}-in"] = self.locations["VRP"][i]

    # ------------------------------------------------------------------- mass
    def _mass_balance(self, node):
        neg = node.get("negated_crossproduct_inertia", "true").lower() != "false"
        vals = {k: 0.0 for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz", "emptywt")}
        cg = (0.0, 0.0, 0.0)
        points = []
        for c in node:
            if c.tag in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz"):
                vals[c.tag] = convert(c.value(), c.get("unit"), "SLUG*FT2", c)
            elif c.tag == "emptywt":
                vals["emptywt"] = convert(c.value(), c.get("unit"), "LBS", c)
            elif c.tag == "location":
                cg = self._location(c, "CG")
            elif c.tag == "pointmass":
                if c.find("form") is not None:
                    raise CompileError("point masses with a <form> are not supported yet", c)
                w = c.find("weight")
                if w is None:
                    raise CompileError("pointmass without <weight>", c)
                points.append((convert(w.value(), w.get("unit"), "LBS", w),
                               self._location(c.find("location"), "pointmass"), c))
            elif c.tag == "documentation":
                continue
            else:
                raise CompileError(f"mass_balance element <{c.tag}> is not supported", c)
        # JSBSim's default (negated_crossproduct_inertia true): the XML gives
        # the tensor's off-diagonal entries, ixz = -integral(x z dm).
        s = 1.0 if neg else -1.0
        base_j = ca.SX(ca.DM([[vals["ixx"], s * vals["ixy"], s * vals["ixz"]],
                              [s * vals["ixy"], vals["iyy"], s * vals["iyz"]],
                              [s * vals["ixz"], s * vals["iyz"], vals["izz"]]]))
        empty = self._free("inertia/empty-weight-lbs", default=vals["emptywt"], role="mass",
                           source=f"{node.file}:{node.line}", lower=0.0)
        pm = []
        for i, (w, loc, c) in enumerate(points):
            sym = self._free(normalize_property(f"inertia/pointmass-weight-lbs[{i}]"), default=w,
                             role="mass", source=f"{c.file}:{c.line}", lower=0.0)
            pm.append((sym, loc))
        weight = empty + sum((p[0] for p in pm), ca.SX(0.0))
        cgv = [(empty * cg[k] + sum((p[0] * p[1][k] for p in pm), ca.SX(0.0))) / weight for k in range(3)]
        self.cg_in = cgv
        mass = weight * SLUG_PER_LB
        j = base_j + self._pm_inertia(empty * SLUG_PER_LB, cg)
        for w, loc in pm:
            j = j + self._pm_inertia(w * SLUG_PER_LB, loc)
        self.mass, self.weight, self.J = mass, weight, j
        self.empty_cg = cg

    def to_body(self, loc):
        """JSBSim's StructuralToBody: structural inches -> body feet from the CG."""
        return ca.vertcat(-(loc[0] - self.cg_in[0]) * INCH_TO_FT,
                          (loc[1] - self.cg_in[1]) * INCH_TO_FT,
                          -(loc[2] - self.cg_in[2]) * INCH_TO_FT)

    def _pm_inertia(self, mass, loc):
        v = self.to_body(loc)
        sv = mass * v
        xx, yy, zz = sv[0] * v[0], sv[1] * v[1], sv[2] * v[2]
        xy, xz, yz = -sv[0] * v[1], -sv[0] * v[2], -sv[1] * v[2]
        return ca.vertcat(ca.horzcat(yy + zz, xy, xz), ca.horzcat(xy, xx + zz, yz),
                          ca.horzcat(xz, yz, xx + yy))

    # ------------------------------------------------------------ ground, prop
    def _ground(self, node):
        for c in node:
            if c.tag == "contact":
                self.contacts.append(self._location(c.find("location"), "contact"))
        if self.contacts:
            self.excluded.append("ground reactions: the compiled model is airborne only "
                                 "(a trim below a contact point raises TrimError)")

    def _propulsion(self, node):
        for c in node:
            if c.tag in ("engine", "tank"):
                raise CompileError(
                    f"JSBSim's built-in <{c.tag}> is not supported by the CasADi compiler: write "
                    "propulsion as function-based external reactions (DESIGN.md)", c)

    # ---------------------------------------------------------------- systems
    def _system(self, node):
        role = node.get("role", "")
        self.systems.append((node.get("name", ""), node.file, role))
        for c in node:
            if c.tag == "property":
                name = normalize_property(c.text)
                default = c.number("value", 0.0)
                lo, hi = c.number("min"), c.number("max")
                kind = "failure" if name.startswith("failures/") else "parameter"
                if kind == "failure" and (lo is None or hi is None or not lo <= default <= hi):
                    raise CompileError(f"failure channel {name}: nominal value {default:g} must lie in its "
                                       f"declared min/max", c)
                if name not in self.declared or not (self.bare and role == "flight-control"):
                    self.declared[name] = (default, lo, hi, kind, c)
        if self.bare and role == "flight-control":
            self.excluded.append(f"flight-control system {node.get('name')!r} ({node.file}): bare airframe")
            # what the left-out laws would write is an input of the bare airframe (0 by default)
            for c in node:
                if c.tag == "channel":
                    for comp in c:
                        if comp.tag not in ("documentation", "description"):
                            self.bare_outputs.update(self._outputs(comp))
            return
        for c in node:
            if c.tag == "channel":
                if self._channel_off(c):
                    continue
                for comp in c:
                    self._component(comp)
            elif c.tag in ("property", "documentation", "description"):
                continue
            elif c.tag == "function":
                self._named_function(c)
            else:
                raise CompileError(f"system element <{c.tag}> is not supported", c)

    def _channel_off(self, channel):
        """Whether a channel is switched off as the model loads, and so left out.

        A channel with ``execute="PROP"`` runs only while PROP is non-zero: an
        on-board law engaged from outside. Declared 0, the compiled model is
        the vehicle as loaded, without it, and PROP is the constant 0 there. A channel that runs at its own
        ``execrate`` is a sampled law, which the continuous-time model cannot
        represent: it must be switched off that way.
        """
        prop = channel.get("execute")
        if prop:
            default = self.declared.get(normalize_property(prop), (None,))[0]
            if default is None:
                raise CompileError(f"channel {channel.get('name')!r}: its execute property {prop!r} "
                                   "must be declared in a <property>", channel)
            if default == 0:
                self.excluded.append(f"channel {channel.get('name')!r} ({channel.file}): off until "
                                     f"{prop} is set")
                # the switch is part of the model as compiled, not a parameter: engaging the channel
                # on the compiled model would engage nothing
                name = normalize_property(prop)
                if name not in self.defs:
                    self.define(name, lambda: ca.SX(0.0), channel)
                return True
        rate = channel.get("execrate")
        if rate not in (None, "", "1"):
            raise CompileError(f"channel {channel.get('name')!r} runs at execrate {rate}: a sampled law the "
                               "continuous-time model cannot hold; give it an execute property declared 0",
                               channel)
        return False

    def _named_function(self, node):
        if not node.get("name"):
            raise CompileError("a function outside an axis needs a name", node)
        self.define(node.get("name"), lambda: function_expr(node, self.get), node)

    def _outputs(self, node):
        outs = [normalize_property(o.text) for o in node.findall("output")]
        if not outs:
            name = node.get("name")
            if not name:
                raise CompileError("component without name or <output>", node)
            outs = [name if "/" in name else "fcs/" + mk_property_name(name)]
        return outs

    def _input(self, node, n=None):
        ins = node.findall("input")
        if not ins:
            raise CompileError("component without <input>", node)
        if n is not None and len(ins) != n:
            raise CompileError(f"expected {n} <input>, found {len(ins)}", node)
        return [self.value_of(i) for i in ins]

    def _param(self, node, tag, default=None):
        c = node.find(tag)
        if c is None:
            if default is None:
                raise CompileError(f"missing <{tag}>", node)
            return ca.SX(default)
        return self.value_of(c)

    def _clip(self, node, value):
        c = node.find("clipto")
        if c is None:
            return value
        if c.get("type") == "cyclic":
            raise CompileError("cyclic <clipto> is not supported", c)
        lo, hi = c.find("min"), c.find("max")
        if lo is not None:
            value = ca.fmax(value, self.value_of(lo))
        if hi is not None:
            value = ca.fmin(value, self.value_of(hi))
        return value

    def _clip_bounds(self, node):
        c = node.find("clipto")
        if c is None:
            return None, None
        lo, hi = c.find("min"), c.find("max")
        return (self.value_of(lo) if lo is not None else None,
                self.value_of(hi) if hi is not None else None)

    def _component(self, node):
        tag = node.tag
        if tag in ("documentation", "description"):
            return
        handler = getattr(self, f"_c_{tag}", None)
        if handler is None:
            raise CompileError(f"system component <{tag}> is not supported by the CasADi compiler", node)
        handler(node)

    def _algebraic(self, node, thunk):
        outs = self._outputs(node)
        first = outs[0]
        self.define(first, thunk, node)
        for o in outs[1:]:
            self.define(o, lambda f=first: self.get(f, node), node)

    def _dynamic(self, node, deriv, out_expr, n_states=1, steady=None):
        """Register a component with `n_states` states; returns state symbols lazily.

        `steady`, a thunk, gives the state at equilibrium when it has a
        closed form (a lag or an actuator settles on its input): trim then
        uses it instead of solving for the state, which a rate limit would
        leave without a gradient.
        """
        outs = self._outputs(node)
        first = outs[0]
        states = [ca.SX.sym(first if n_states == 1 else f"{first}#{k}") for k in range(n_states)]
        y = ca.SX.sym(f"{first}#out")
        dyn = _Dynamic(first, node, states[0] if n_states == 1 else ca.vertcat(*states), y,
                       lambda: out_expr(states), lambda: deriv(states), steady)
        self.dynamics.append(dyn)
        self.define(first, lambda: y, node)
        for o in outs[1:]:
            self.define(o, lambda f=first: self.get(f, node), node)

    # algebraic components
    def _c_fcs_function(self, node):
        fn = node.find("function")
        if fn is None:
            raise CompileError("fcs_function without <function>", node)
        self._algebraic(node, lambda: self._clip(node, function_expr(fn, self.get)))

    def _c_summer(self, node):
        def f():
            total = sum(self._input(node), ca.SX(0.0))
            return self._clip(node, total + self._param(node, "bias", 0.0))
        self._algebraic(node, f)

    def _c_pure_gain(self, node):
        self._algebraic(node, lambda: self._clip(node, self._param(node, "gain", 1.0) * self._input(node, 1)[0]))

    def _c_scheduled_gain(self, node):
        def f():
            t = node.find("table")
            if t is None:
                raise CompileError("scheduled_gain without <table>", node)
            return self._clip(node, table_expr(t, self.get) * self._input(node, 1)[0]
                              * self._param(node, "gain", 1.0))
        self._algebraic(node, f)

    def _c_aerosurface_scale(self, node):
        def f():
            x = self._input(node, 1)[0]
            dom, rng = node.find("domain"), node.find("range")
            dmin = self.value_of(dom.find("min")) if dom is not None else ca.SX(-1.0)
            dmax = self.value_of(dom.find("max")) if dom is not None else ca.SX(1.0)
            rmin = self.value_of(rng.find("min")) if rng is not None else ca.SX(0.0)
            rmax = self.value_of(rng.find("max")) if rng is not None else ca.SX(0.0)
            zc = node.find("zero_centered")
            centred = zc is None or zc.text.strip().lower() not in ("0", "false")
            if centred:
                out = ca.if_else(x == 0, 0.0, ca.if_else(x > 0, x / dmax * rmax, x / dmin * rmin))
            else:
                out = rmin + (x - dmin) * (rmax - rmin) / (dmax - dmin)
            return self._clip(node, out * self._param(node, "gain", 1.0))
        self._algebraic(node, f)

    def _c_deadband(self, node):
        def f():
            x = self._input(node, 1)[0]
            w = self._param(node, "width", 0.0) / 2.0
            out = ca.if_else(x > w, x - w, ca.if_else(x < -w, x + w, 0.0))
            return self._clip(node, out * self._param(node, "gain", 1.0))
        self._algebraic(node, f)

    _OPS = {"EQ": "==", "==": "==", "NE": "!=", "!=": "!=", "LT": "<", "<": "<", "LE": "<=",
            "<=": "<=", "GT": ">", ">": ">", "GE": ">=", ">=": ">="}

    def _condition(self, node):
        logic = node.get("logic", "AND").upper()
        terms = []
        for line in node.text.strip().splitlines():
            parts = line.split()
            if not parts:
                continue
            if len(parts) != 3 or parts[1].upper() not in self._OPS:
                raise CompileError(f"bad condition {line.strip()!r}", node)
            a, b = self.value_of(node, parts[0]), self.value_of(node, parts[2])
            op = self._OPS[parts[1].upper()]
            terms.append({"==": a == b, "!=": a != b, "<": a < b, "<=": a <= b,
                          ">": a > b, ">=": a >= b}[op])
        for c in node.findall("test"):
            terms.append(self._condition(c))
        if not terms:
            raise CompileError("empty condition", node)
        out = terms[0]
        for t in terms[1:]:
            out = ca.logic_and(out, t) if logic == "AND" else ca.logic_or(out, t)
        return out

    def _c_switch(self, node):
        def f():
            default = node.find("default")
            if default is None:
                raise CompileError("a switch without <default> keeps its last value: not "
                                   "supported by the CasADi compiler", node)
            out = self.value_of(default, default.get("value"))
            tests = node.findall("test")
            for t in reversed(tests):
                out = ca.if_else(self._condition(t), self.value_of(t, t.get("value")), out)
            return self._clip(node, out)
        self._algebraic(node, f)

    # dynamic components
    def _c_lag_filter(self, node):
        self._dynamic(node, lambda s: self._param(node, "c1") * (self._input(node, 1)[0] - s[0]),
                      lambda s: self._clip(node, s[0]), steady=lambda: self._input(node, 1)[0])

    def _c_washout_filter(self, node):
        self._dynamic(node, lambda s: self._param(node, "c1") * (self._input(node, 1)[0] - s[0]),
                      lambda s: self._clip(node, self._input(node, 1)[0] - s[0]))

    def _c_lead_lag_filter(self, node):
        def coeffs():
            return [self._param(node, f"c{k}", 0.0) for k in (1, 2, 3, 4)]

        def deriv(s):
            c1, c2, c3, c4 = coeffs()
            u = self._input(node, 1)[0]
            return -(c4 / c3) * s[0] + (c2 - c1 * c4 / c3) / c3 * u

        def out(s):
            c1, c2, c3, c4 = coeffs()
            return self._clip(node, (c1 / c3) * self._input(node, 1)[0] + s[0])
        c3 = node.find("c3")
        if c3 is None or c3.text.strip() in ("0", "0.0"):
            raise CompileError("lead_lag_filter with c3 = 0 (a pure derivative) has no state form", node)
        self._dynamic(node, deriv, out)

    def _c_second_order_filter(self, node):
        def coeffs():
            return [self._param(node, f"c{k}", 0.0) for k in range(1, 7)]

        def deriv(s):
            c1, c2, c3, c4, c5, c6 = coeffs()
            u = self._input(node, 1)[0]
            # controllable canonical form of (c1 s^2 + c2 s + c3)/(c4 s^2 + c5 s + c6)
            return ca.vertcat(s[1], (u - (c6 / c4) * s[0] - (c5 / c4) * s[1]))

        def out(s):
            c1, c2, c3, c4, c5, c6 = coeffs()
            u = self._input(node, 1)[0]
            d = c1 / c4
            return self._clip(node, ((c3 / c4 - d * c6 / c4) * s[0] + (c2 / c4 - d * c5 / c4) * s[1]) + d * u)
        self._dynamic(node, deriv, out, n_states=2)

    def _c_integrator(self, node):
        def deriv(s):
            rate = self._param(node, "c1", 1.0) * self._input(node, 1)[0]
            rate = self._antiwindup(node, s[0], rate)
            trig = node.find("trigger")
            if trig is not None:
                # JSBSim zeroes the integrator each step the trigger is set:
                # continuously, a reset within one time step.
                rate = ca.if_else(ca.fabs(self.value_of(trig)) > 1e-6, -s[0] / self.get("simulation/dt"), rate)
            return rate
        self._dynamic(node, deriv, lambda s: self._clip(node, s[0]))

    def _antiwindup(self, node, s, rate):
        lo, hi = self._clip_bounds(node)
        if hi is not None:
            rate = ca.if_else(ca.logic_and(s >= hi, rate > 0), 0.0, rate)
        if lo is not None:
            rate = ca.if_else(ca.logic_and(s <= lo, rate < 0), 0.0, rate)
        return rate

    def _c_pid(self, node):
        kd = node.find("kd")
        if kd is not None and node.find("pvdot") is None and kd.text.strip() not in ("0", "0.0"):
            raise CompileError("a pid whose derivative acts on the input's difference has no "
                               "continuous form: give <pvdot>", node)

        def deriv(s):
            rate = self._param(node, "ki", 0.0) * self._input(node, 1)[0]
            trig = node.find("trigger")
            if trig is not None:
                rate = ca.if_else(ca.fabs(self.value_of(trig)) > 1e-6, 0.0, rate)
            return rate

        def out(s):
            u = self._input(node, 1)[0]
            y = self._param(node, "kp", 0.0) * u + s[0]
            if node.find("pvdot") is not None:
                y = y + self._param(node, "kd", 0.0) * self.value_of(node.find("pvdot"))
            return self._clip(node, y)
        self._dynamic(node, deriv, out)

    def _c_actuator(self, node):
        for bad in ("hysteresis_width", "delay"):
            c = node.find(bad)
            if c is not None and c.text.strip() not in ("0", "0.0"):
                raise CompileError(f"actuator <{bad}> has no continuous form in the CasADi compiler", node)
        name = node.get("name", "")
        base = name if "/" in name else "fcs/" + mk_property_name(name)
        mal = {k: self._free(f"{base}/malfunction/{k}", default=0.0, role="failure", lower=0.0, upper=1.0,
                             source=f"{node.file}:{node.line}")
               for k in ("fail_zero", "fail_hardover", "fail_stuck")}
        lo, hi = self._clip_bounds(node)

        def commanded():
            u = self._input(node, 1)[0]
            u = ca.if_else(mal["fail_zero"] != 0, 0.0, u)
            if lo is not None and hi is not None:
                u = ca.if_else(mal["fail_hardover"] != 0, ca.if_else(u < 0, lo, hi), u)
            return u

        def rate_limits():
            lims = {"incr": None, "decr": None}
            for c in node.findall("rate_limit"):
                v = self.value_of(c)
                sense = c.get("sense", "")
                if sense.startswith("incr"):
                    lims["incr"] = v
                elif sense.startswith("decr"):
                    lims["decr"] = v
                else:
                    lims["incr"] = lims["decr"] = v
            return lims

        def post(y):
            w = node.find("deadband_width")
            if w is not None:
                half = self.value_of(w) / 2.0
                y = ca.if_else(y > half, y - half, ca.if_else(y < -half, y + half, 0.0))
            b = node.find("bias")
            if b is not None:
                y = y + self.value_of(b)
            return self._clip(node, y)

        if node.find("lag") is None:
            # No lag: the output is the command. Its state is the last
            # position before a fail_stuck, tracking the command within one
            # time step; it is seen only when the actuator sticks. A rate
            # limit acts only on large, fast commands and is left out here.
            if node.findall("rate_limit"):
                self.excluded.append(f"rate limit of actuator {name!r} without lag ({node.file}:{node.line})")
            stuck = mal["fail_stuck"] != 0
            self._dynamic(
                node, lambda s: ca.if_else(stuck, 0.0, (commanded() - s[0]) / self.get("simulation/dt")),
                lambda s: post(ca.if_else(stuck, s[0], commanded())), steady=commanded)
            return

        def deriv(s):
            rate = self._param(node, "lag") * (commanded() - s[0])
            lims = rate_limits()
            if lims["incr"] is not None:
                rate = ca.fmin(rate, lims["incr"])
            if lims["decr"] is not None:
                rate = ca.fmax(rate, -lims["decr"])
            return ca.if_else(mal["fail_stuck"] != 0, 0.0, rate)
        self._dynamic(node, deriv, lambda s: post(s[0]), steady=commanded)

    # ----------------------------------------------------------- aerodynamics
    def _aerodynamics(self, node):
        axes = {}
        for c in node:
            if c.tag == "axis":
                name = c.get("name", "").upper()
                funcs = [f for f in c if f.tag == "function"]
                for f in c:
                    if f.tag not in ("function", "documentation", "description"):
                        raise CompileError(f"axis element <{f.tag}> is not supported", f)
                if c.get("frame") and c.get("frame").upper() not in ("BODY",):
                    raise CompileError(f"axis frame {c.get('frame')!r} is not supported yet", c)
                axes[name] = (c, funcs)
                for f in funcs:
                    if f.get("name"):
                        self.define(f.get("name"), lambda f=f: function_expr(f, self.get), f)
            elif c.tag == "function":
                self._named_function(c)
            elif c.tag in ("alphalimits", "hysteresis_limits", "documentation", "description"):
                self.excluded.append(f"aerodynamics <{c.tag}> (only used by aero/stall-hyst-norm, "
                                     "which the compiler does not provide)")
            else:
                raise CompileError(f"aerodynamics element <{c.tag}> is not supported", c)
        names = set(axes)
        wind, axial, body = {"DRAG", "SIDE", "LIFT"}, {"AXIAL", "SIDE", "NORMAL"}, {"X", "Y", "Z"}
        moments = {"ROLL", "PITCH", "YAW"}
        forces = names - moments
        if forces and not (forces <= wind or forces <= axial or forces <= body):
            raise CompileError(f"mixed or unknown aerodynamic axes {sorted(forces)}", node)
        if names - wind - axial - body - moments:
            raise CompileError(f"unknown aerodynamic axes {sorted(names - wind - axial - body - moments)}", node)
        self.aero_axes = axes
        self.aero_system = ("wind" if forces & {"DRAG", "LIFT"} else "axial" if forces & {"AXIAL", "NORMAL"}
                            else "body")

    def _axis_sum(self, name, target):
        if name not in self.aero_axes:
            return ca.SX(0.0)
        node, funcs = self.aero_axes[name]
        total = ca.SX(0.0)
        for f in funcs:
            total = total + (self.get(f.get("name"), f) if f.get("name") else function_expr(f, self.get))
        return convert(total, node.get("unit"), target, node) if node.get("unit") else total

    # -------------------------------------------------------------- externals
    def _external(self, node):
        self.ext_forces, self.ext_moments = [], []
        for c in node:
            if c.tag not in ("force", "moment"):
                if c.tag in ("documentation", "description", "property"):
                    continue
                raise CompileError(f"external_reactions element <{c.tag}> is not supported", c)
            name = c.get("name")
            if not name:
                raise CompileError(f"<{c.tag}> without a name", c)
            frame = c.get("frame", "BODY").upper()
            if frame not in ("BODY", "LOCAL", "WIND"):
                raise CompileError(f"external {c.tag} frame {frame!r} is not supported", c)
            fn = c.find("function")
            base = f"external_reactions/{name}"
            if fn is None:
                mag = self._free(f"{base}/magnitude" if c.tag == "force" else f"{base}/magnitude-lbsft",
                                 default=0.0, role="parameter", source=f"{c.file}:{c.line}")
            else:
                mag = None
            d = c.find("direction")
            if d is None:
                raise CompileError(f"<{c.tag}> without <direction>", c)
            # JSBSim normalises the XML direction when it loads; a direction
            # written at run time is used as it is (not normalised)
            raw = [(d.find(a).value() if d.find(a) is not None else 0.0) for a in "xyz"]
            norm = math.sqrt(sum(v * v for v in raw)) or 1.0
            dirs = []
            for k, a in enumerate("xyz"):
                key = f"{base}/{a}" if c.tag == "force" else f"{base}/{'lmn'[k]}"
                dirs.append(self._free(key, default=raw[k] / norm, role="parameter", source=f"{d.file}:{d.line}"))
            loc = None
            if c.tag == "force":
                loc0 = self._location(c.find("location"), "force")
                loc = [self._free(f"{base}/location-{a}-in", default=loc0[k], role="parameter",
                                  source=f"{c.file}:{c.line}") for k, a in enumerate("xyz")]
            entry = (name, frame, fn, mag, dirs, loc, c)
            (self.ext_forces if c.tag == "force" else self.ext_moments).append(entry)
            if fn is not None:
                prop = f"{base}/magnitude" if c.tag == "force" else f"{base}/magnitude-lbsft"
                self.define(prop, lambda fn=fn: function_expr(fn, self.get), c)

    # ---------------------------------------------------------- builtins, EOM
    @property
    def builtins(self):
        if not hasattr(self, "_builtins"):
            self._builtins = self._make_builtins()
        return self._builtins

    def _make_builtins(self):
        x = self.x
        # placeholders for the accelerations sensors read, replaced in _late_bindings by the
        # equations of motion's values (forces may not depend on them)
        acc = self.accel_symbols = {w: ca.SX.sym(f"accelerations/{w}") for w in ("Nz", "pdot", "qdot", "rdot")}
        lat, lon = x["lat"], x["lon"]
        phi, theta, psi = x["phi"], x["theta"], x["psi"]
        r_ec = planet.geodetic_to_ecef(lat, lon, self.h_ft)
        self.r_ec = r_ec
        h_sl = planet.altitude_asl(r_ec)
        self.h_sl = h_sl
        terrain = self._free("position/terrain-elevation-asl-ft", default=0.0, role="environment")
        t, p, rho, a = planet.atmosphere(h_sl)
        t0, p0, rho0, a0 = planet.sea_level()
        tb2l = planet.body_to_ned(phi, theta, psi)   # local NED (geodetic) <- body
        self.tb2l = tb2l
        slat, clat, slon, clon = ca.sin(lat), ca.cos(lat), ca.sin(lon), ca.cos(lon)
        self.tec2l = ca.vertcat(ca.horzcat(-slat * clon, -slat * slon, clat),
                                ca.horzcat(-slon, clon, 0.0),
                                ca.horzcat(-clat * clon, -clat * slon, -slat))
        v_ned = ca.mtimes(tb2l, self.uvw)
        self.v_ned = v_ned
        wind = ca.vertcat(*[self._free(f"atmosphere/wind-{d}-fps", default=0.0, role="wind")
                            for d in ("north", "east", "down")])
        aero_uvw = self.uvw - ca.mtimes(tb2l.T, wind)
        self.aero_uvw = aero_uvw
        ua, va, wa = aero_uvw[0], aero_uvw[1], aero_uvw[2]
        muw = ua * ua + wa * wa
        v2 = muw + va * va
        vt = ca.if_else(v2 > 0, ca.sqrt(v2), 0.0)   # differentiable in a hover (no wind)
        alpha = ca.if_else(ca.logic_and(vt > 0.001, muw >= 1e-6), ca.atan2(wa, ua), 0.0)
        beta = ca.if_else(vt > 0.001, ca.atan2(va, ca.sqrt(muw)), 0.0)
        self.alpha, self.beta, self.vt = alpha, beta, vt
        qbar = 0.5 * rho * vt * vt
        m = self.metrics if hasattr(self, "metrics") else {"wingspan": 0.0, "chord": 0.0, "wingarea": 0.0}
        grav = planet.gravitation_ecef(r_ec)
        self.grav_ec = grav
        b = {
            "position/h-sl-ft": lambda: h_sl, "position/h-sl-meters": lambda: h_sl * FT,
            "position/geod-alt-ft": lambda: self.h_ft, "position/h-agl-ft": lambda: h_sl - terrain,
            "position/lat-geod-rad": lambda: lat, "position/lat-geod-deg": lambda: lat * 180.0 / math.pi,
            "position/long-gc-rad": lambda: lon, "position/long-gc-deg": lambda: lon * 180.0 / math.pi,
            "position/lat-gc-rad": lambda: ca.atan2(r_ec[2], ca.sqrt(r_ec[0] ** 2 + r_ec[1] ** 2)),
            "position/radius-to-vehicle-ft": lambda: ca.norm_2(r_ec),
            "attitude/phi-rad": lambda: phi, "attitude/theta-rad": lambda: theta,
            "attitude/psi-rad": lambda: psi, "attitude/roll-rad": lambda: phi,
            "attitude/pitch-rad": lambda: theta, "attitude/heading-true-rad": lambda: psi,
            "attitude/phi-deg": lambda: phi * 180.0 / math.pi,
            "attitude/theta-deg": lambda: theta * 180.0 / math.pi,
            "attitude/psi-deg": lambda: psi * 180.0 / math.pi,
            "velocities/u-fps": lambda: self.uvw[0], "velocities/v-fps": lambda: self.uvw[1],
            "velocities/w-fps": lambda: self.uvw[2], "velocities/p-rad_sec": lambda: self.pqr[0],
            "velocities/q-rad_sec": lambda: self.pqr[1], "velocities/r-rad_sec": lambda: self.pqr[2],
            # the body's rate relative to the inertial frame (what a gyro senses): JSBSim's vPQRi
            "velocities/pi-rad_sec": lambda: self._pqr_i()[0], "velocities/qi-rad_sec": lambda: self._pqr_i()[1],
            "velocities/ri-rad_sec": lambda: self._pqr_i()[2],
            "velocities/p-aero-rad_sec": lambda: self.pqr[0], "velocities/q-aero-rad_sec": lambda: self.pqr[1],
            "velocities/r-aero-rad_sec": lambda: self.pqr[2],
            "velocities/v-north-fps": lambda: v_ned[0], "velocities/v-east-fps": lambda: v_ned[1],
            "velocities/v-down-fps": lambda: v_ned[2], "velocities/h-dot-fps": lambda: -v_ned[2],
            "velocities/u-aero-fps": lambda: ua, "velocities/v-aero-fps": lambda: va,
            "velocities/w-aero-fps": lambda: wa, "velocities/vt-fps": lambda: vt,
            "velocities/vtrue-kts": lambda: vt * FPS_TO_KTS, "velocities/mach": lambda: vt / a,
            "velocities/ve-fps": lambda: vt * ca.sqrt(rho / rho0),
            "velocities/ve-kts": lambda: vt * ca.sqrt(rho / rho0) * FPS_TO_KTS,
            "aero/alpha-rad": lambda: alpha, "aero/beta-rad": lambda: beta,
            "aero/alpha-deg": lambda: alpha * 180.0 / math.pi, "aero/beta-deg": lambda: beta * 180.0 / math.pi,
            "aero/mag-beta-rad": lambda: ca.fabs(beta), "aero/mag-beta-deg": lambda: ca.fabs(beta) * 180.0 / math.pi,
            "aero/qbar-psf": lambda: qbar, "aero/qbarUW-psf": lambda: 0.5 * rho * muw,
            "aero/qbarUV-psf": lambda: 0.5 * rho * (ua * ua + va * va),
            "aero/qbar-area": lambda: qbar * m["wingarea"],
            "aero/bi2vel": lambda: ca.if_else(vt > 0.0, m["wingspan"] / (2.0 * vt), 0.0),
            "aero/ci2vel": lambda: ca.if_else(vt > 0.0, m["chord"] / (2.0 * vt), 0.0),
            "atmosphere/T-R": lambda: t, "atmosphere/P-psf": lambda: p,
            "atmosphere/rho-slugs_ft3": lambda: rho, "atmosphere/a-fps": lambda: a,
            "atmosphere/T-sl-R": lambda: ca.SX(t0), "atmosphere/P-sl-psf": lambda: ca.SX(p0),
            "atmosphere/rho-sl-slugs_ft3": lambda: ca.SX(rho0), "atmosphere/a-sl-fps": lambda: ca.SX(a0),
            "atmosphere/sigma": lambda: rho / rho0, "atmosphere/delta": lambda: p / p0,
            "atmosphere/theta": lambda: t / t0, "atmosphere/a-ratio": lambda: a / a0,
            "accelerations/gravity-ft_sec2": lambda: ca.norm_2(grav),
            "inertia/mass-slugs": lambda: self.mass, "inertia/weight-lbs": lambda: self.weight,
            "inertia/cg-x-in": lambda: self.cg_in[0], "inertia/cg-y-in": lambda: self.cg_in[1],
            "inertia/cg-z-in": lambda: self.cg_in[2],
            "inertia/ixx-slugs_ft2": lambda: self.J[0, 0], "inertia/iyy-slugs_ft2": lambda: self.J[1, 1],
            "inertia/izz-slugs_ft2": lambda: self.J[2, 2], "inertia/ixy-slugs_ft2": lambda: self.J[0, 1],
            "inertia/ixz-slugs_ft2": lambda: self.J[0, 2], "inertia/iyz-slugs_ft2": lambda: self.J[1, 2],
            "simulation/dt": lambda: self._free("simulation/dt", default=self.dt, role="environment"),
            "aero/alphadot-rad_sec": lambda: self._rate_symbol("alphadot"),
            "aero/betadot-rad_sec": lambda: self._rate_symbol("betadot"),
            "accelerations/Nz": lambda: acc["Nz"],
            "accelerations/pdot-rad_sec2": lambda: acc["pdot"],
            "accelerations/qdot-rad_sec2": lambda: acc["qdot"],
            "accelerations/rdot-rad_sec2": lambda: acc["rdot"],
            "aero/alphadot-deg_sec": lambda: self._rate_symbol("alphadot") * 180.0 / math.pi,
            "aero/betadot-deg_sec": lambda: self._rate_symbol("betadot") * 180.0 / math.pi,
        }
        for k, v in getattr(self, "builtins_metrics", {}).items():
            b[k] = lambda v=v: ca.SX(v)
        return b

    def _rate_symbol(self, which):
        """Placeholder for alphadot or betadot, solved for in :meth:`_finish`."""
        if not hasattr(self, "rate_symbols"):
            self.rate_symbols = {}
        if which not in self.rate_symbols:
            self.rate_symbols[which] = ca.SX.sym(which)
        return self.rate_symbols[which]

    def _finish(self):
        """Forces, moments and the equations of motion."""
        self.builtins  # noqa: B018  (creates frame matrices)
        # every property a system defines, so that the free variables read
        # only by outputs (sensors) exist before the model fixes its inputs
        for name in list(self.defs):
            self.get(name)
        self._aero_forces()
        self._external_forces()
        zero = ca.SX.zeros(3, 1)
        self.F = {"aerodynamic": self.f_aero, "external": self.f_ext, "propulsion": zero}
        self.M = {"aerodynamic": self.m_aero, "external": self.m_ext, "propulsion": zero}
        f_tot = self.f_aero + self.f_ext
        m_tot = self.m_aero + self.m_ext
        self.f_total = f_tot
        self._eom(f_tot, m_tot)
        # dynamic components: derivatives, outputs
        self.dyn_out = {d.name: d.out_expr() for d in self.dynamics}
        self.dyn_deriv = {d.name: d.deriv() for d in self.dynamics}
        self._late_bindings()

    def _late_bindings(self):
        """Replace placeholders fixed only once the whole model is known.

        * A point-mass weight a system writes (e.g. an engine that separates)
          was a free parameter while the mass balance was built.
        * alphadot and betadot: JSBSim computes them from the accelerations
          of the previous step, so at a consistent state they solve
          ``z = g(uvw_dot(z))``. The forces are affine in them in every model
          we know; the solution is then exact, and anything else is refused.
        """
        old, new = [], []
        for name in [n for n in self.free if n in self.defs]:
            old.append(self.free.pop(name))
            self.free_info.pop(name)
            new.append(self.get(name))
        # the accelerations sensors read (all of them: an output may read one later)
        acc = self.accel_symbols
        syms = ca.vertcat(*acc.values())
        for what in (self.f_total, self.m_aero + self.m_ext):
            if ca.depends_on(what, syms):
                raise CompileError("a force or moment depends on an acceleration the model "
                                   "measures (accelerations/...): an algebraic loop JSBSim "
                                   "would break with a one-step delay")
        # JSBSim: Nz = -(F_z / m) / standard gravity; pdot..rdot the body angular accelerations
        value = {"Nz": -self.f_total[2] / self.mass / planet.G0,
                 "pdot": self.pqr_dot[0], "qdot": self.pqr_dot[1], "rdot": self.pqr_dot[2]}
        for which, sym in acc.items():
            old.append(sym)
            new.append(value[which])
        self.late = (ca.vertcat(*old), ca.vertcat(*new)) if old else None
        self._substitute_all()
        syms = getattr(self, "rate_symbols", {})
        # forces and accelerations with alphadot, betadot still free, for the
        # equivalence check (which feeds JSBSim's own values)
        self.rates = None
        self.with_rates = {a: getattr(self, a) for a in _CHECKED}
        if not syms:
            return
        for which in ("alphadot", "betadot"):   # either may be read later (outputs)
            self._rate_symbol(which)
        z = ca.vertcat(*syms.values())
        ud = self.uvw_dot_fps2
        ua, va, wa = self.aero_uvw[0], self.aero_uvw[1], self.aero_uvw[2]
        muw = ua * ua + wa * wa
        vt = self.vt
        vtdot = (ua * ud[0] + va * ud[1] + wa * ud[2]) / vt
        ok = ca.logic_and(vt > 0.001, muw >= 1e-6)
        g = {"alphadot": ca.if_else(ok, (ua * ud[2] - wa * ud[0]) / muw, 0.0),
             "betadot": ca.if_else(ok, (ud[1] * vt - va * vtdot) / (vt * ca.sqrt(muw)), 0.0)}
        r = ca.vertcat(*[g[k] for k in syms]) - z
        jac = ca.jacobian(r, z)
        if ca.depends_on(jac, z):
            raise CompileError("alphadot or betadot enters the forces nonlinearly: the compiler "
                               "solves only affine dependence")
        zeros = ca.SX.zeros(z.numel(), 1)
        self.rates = (z, -ca.solve(ca.substitute(jac, z, zeros), ca.substitute(r, z, zeros)))
        self.late = (ca.vertcat(self.late[0], z), ca.vertcat(self.late[1], self.rates[1])) \
            if self.late is not None else self.rates
        self._substitute_all()

    def _substitute_all(self):
        if self.late is None:
            return
        self.rigid_dot = [self.resolve(e) for e in self.rigid_dot]
        for attr in _CHECKED + ("specific_force",):
            setattr(self, attr, self.resolve(getattr(self, attr)))
        self.F = {k: self.resolve(v) for k, v in self.F.items()}
        self.M = {k: self.resolve(v) for k, v in self.M.items()}
        self.dyn_out = {k: self.resolve(v) for k, v in self.dyn_out.items()}
        self.dyn_deriv = {k: self.resolve(v) for k, v in self.dyn_deriv.items()}

    def resolve(self, e):
        """`e` with the late-bound placeholders replaced (see :meth:`_late_bindings`)."""
        if self.late is None:
            return e
        for _ in range(3):
            if not ca.depends_on(e, self.late[0]):
                return e
            e = ca.substitute(e, self.late[0], self.late[1])
        return e

    def _aero_forces(self):
        if not hasattr(self, "aero_axes"):
            self.f_aero = self.m_aero = ca.SX.zeros(3, 1)
            return
        s = self.aero_system
        if s == "wind":
            fw = ca.vertcat(-self._axis_sum("DRAG", "LBS"), self._axis_sum("SIDE", "LBS"),
                            -self._axis_sum("LIFT", "LBS"))
            ca_, sa, cb, sb = ca.cos(self.alpha), ca.sin(self.alpha), ca.cos(self.beta), ca.sin(self.beta)
            tw2b = ca.vertcat(ca.horzcat(ca_ * cb, -ca_ * sb, -sa), ca.horzcat(sb, cb, 0.0),
                              ca.horzcat(sa * cb, -sa * sb, ca_))
            fb = ca.mtimes(tw2b, fw)
        elif s == "axial":
            fb = ca.vertcat(-self._axis_sum("AXIAL", "LBS"), self._axis_sum("SIDE", "LBS"),
                            -self._axis_sum("NORMAL", "LBS"))
        else:
            fb = ca.vertcat(self._axis_sum("X", "LBS"), self._axis_sum("Y", "LBS"), self._axis_sum("Z", "LBS"))
        m_rp = ca.vertcat(self._axis_sum("ROLL", "LBS*FT"), self._axis_sum("PITCH", "LBS*FT"),
                          self._axis_sum("YAW", "LBS*FT"))
        arm = self.to_body(self.locations["AERORP"])
        self.f_aero = fb
        self.m_aero = m_rp + ca.cross(arm, fb)

    def _frame(self, frame):
        if frame == "BODY":
            return ca.SX.eye(3)
        if frame == "LOCAL":
            return self.tb2l.T
        ca_, sa, cb, sb = ca.cos(self.alpha), ca.sin(self.alpha), ca.cos(self.beta), ca.sin(self.beta)
        return ca.vertcat(ca.horzcat(ca_ * cb, -ca_ * sb, -sa), ca.horzcat(sb, cb, 0.0),
                          ca.horzcat(sa * cb, -sa * sb, ca_))

    def _external_forces(self):
        f = ca.SX.zeros(3, 1)
        m = ca.SX.zeros(3, 1)
        for name, frame, fn, mag, dirs, loc, node in getattr(self, "ext_forces", []):
            magnitude = self.get(f"external_reactions/{name}/magnitude", node) if fn is not None else mag
            d = ca.vertcat(*dirs)
            force = ca.mtimes(self._frame(frame), magnitude * d)
            f = f + force
            m = m + ca.cross(self.to_body(loc), force)
        for name, frame, fn, mag, dirs, loc, node in getattr(self, "ext_moments", []):
            magnitude = self.get(f"external_reactions/{name}/magnitude-lbsft", node) if fn is not None else mag
            d = ca.vertcat(*dirs)
            m = m + ca.mtimes(self._frame(frame), magnitude * d)
        self.f_ext, self.m_ext = f, m

    def _pqr_i(self):
        """Body rates relative to the inertial frame: relative to the Earth plus its rotation, body axes."""
        tec2b = ca.mtimes(self.tb2l.T, self.tec2l)
        return self.pqr + ca.mtimes(tec2b, ca.vertcat(0.0, 0.0, planet.OMEGA))

    def _eom(self, f, m):
        """Body-axis 6-DoF equations on the rotating WGS84 Earth (as JSBSim)."""
        tl2b = self.tb2l.T
        tec2b = ca.mtimes(tl2b, self.tec2l)
        omega_b = ca.mtimes(tec2b, ca.vertcat(0.0, 0.0, planet.OMEGA))
        omega_ec = ca.vertcat(0.0, 0.0, planet.OMEGA)
        centrifugal = ca.cross(omega_ec, ca.cross(omega_ec, self.r_ec))
        g_b = ca.mtimes(tec2b, self.grav_ec - centrifugal)
        uvw_dot = f / self.mass + g_b - ca.cross(self.pqr + 2.0 * omega_b, self.uvw)
        w_bi = self.pqr + omega_b
        jinv = ca.inv(self.J)
        pqri_dot = ca.mtimes(jinv, m - ca.cross(w_bi, ca.mtimes(self.J, w_bi)))
        pqr_dot = pqri_dot + ca.cross(w_bi, omega_b)
        lat = self.x["lat"]
        r_m, r_n = planet.radii(lat)
        vn, ve, vd = self.v_ned[0], self.v_ned[1], self.v_ned[2]
        lat_dot = vn / (r_m + self.h_ft)
        lon_dot = ve / ((r_n + self.h_ft) * ca.cos(lat))
        h_dot = -vd
        # body rates relative to the local frame, then Euler angle rates
        w_le = ca.vertcat(lon_dot * ca.cos(lat), -lat_dot, -lon_dot * ca.sin(lat))
        w_bl = self.pqr - ca.mtimes(tl2b, w_le)
        phi, theta = self.x["phi"], self.x["theta"]
        p, q, r = w_bl[0], w_bl[1], w_bl[2]
        phi_dot = p + (q * ca.sin(phi) + r * ca.cos(phi)) * ca.tan(theta)
        theta_dot = q * ca.cos(phi) - r * ca.sin(phi)
        psi_dot = (q * ca.sin(phi) + r * ca.cos(phi)) / ca.cos(theta)
        self.uvw_dot_fps2, self.pqr_dot = uvw_dot, pqr_dot
        self.rigid_dot = [lat_dot, lon_dot, h_dot * FT, uvw_dot[0] * FT, uvw_dot[1] * FT, uvw_dot[2] * FT,
                          phi_dot, theta_dot, psi_dot, pqr_dot[0], pqr_dot[1], pqr_dot[2]]
        self.specific_force = f / self.mass * FT   # m/s^2, body
