"""Loads sead's exports with the loaders operators' tools use, and compares what they read
with the mission report.

Usage: check_exports.py DIR [DIR ...]   (each DIR written by `sead plan` for a scenario with
an origin: report.json, <uav>.plan, <uav>.waypoints, mission.geojson, mission.kml)

- pymavlink's mavwp.MAVWPLoader loads every QGC WPL 110 file; its items must be the .plan's
  items after a home row, at the positions the report gives (converted with pymap3d, an
  implementation of the geodesy independent of sead's).
- MAVSDK's MissionRaw.import_qgroundcontrol_mission imports every .plan (MAVSDK runs in
  this process; it needs a connected autopilot, which a pymavlink heartbeat stands in for).
- geojson validates mission.geojson; fastkml parses mission.kml against the KML 2.2 schema.
- check_plan_structure checks each .plan against the fields QGroundControl documents.

Exits non-zero, with the reason, on the first difference.
"""

import json
import math
import socket
import sys
import threading
import time
from importlib.metadata import version
from pathlib import Path

import fastkml
import geojson
import pymap3d
from mavsdk import ComponentType, Configuration, LogLevel, Mavsdk, log_subscribe
from mavsdk.plugins.mission_raw import MissionRaw
from pymavlink import mavutil, mavwp

NAV_WAYPOINT, NAV_LOITER_TURNS, NAV_TAKEOFF, DO_CHANGE_SPEED = 16, 18, 22, 178
# 1e-7 degree is about 1 cm; MAVSDK rounds to 1e-7 degree (MISSION_ITEM_INT).
DEG_TOL = 2e-7
ON_PATH_TOL_M = 0.01


class Mismatch(Exception):
    """An export that its loader reads differently from the report."""


def expect(condition, message):
    if not condition:
        raise Mismatch(message)


class Frame:
    """The report's local frame: east-north metres on the tangent plane at the origin."""

    def __init__(self, origin):
        self.lat0 = origin["lat_deg"]
        self.lon0 = origin["lon_deg"]
        self.alt0 = origin.get("alt_m", 0.0)

    def to_geodetic(self, x, y):
        lat, lon, _ = pymap3d.enu2geodetic(x, y, 0.0, self.lat0, self.lon0, self.alt0)
        return float(lat), float(lon)

    def to_local(self, lat, lon):
        """Where the ellipsoid normal at (lat, lon) meets the tangent plane."""
        e0, n0, u0 = pymap3d.geodetic2enu(lat, lon, self.alt0, self.lat0, self.lon0, self.alt0)
        e1, n1, u1 = pymap3d.geodetic2enu(
            lat, lon, self.alt0 + 1.0, self.lat0, self.lon0, self.alt0
        )
        h = -u0 / (u1 - u0)
        return e0 + h * (e1 - e0), n0 + h * (n1 - n0)


def distance_to_piece(x, y, piece):
    if piece["kind"] == "segment":
        (ax, ay), (bx, by) = (piece["start"]["x_m"], piece["start"]["y_m"]), (
            piece["end"]["x_m"],
            piece["end"]["y_m"],
        )
        dx, dy = bx - ax, by - ay
        t = ((x - ax) * dx + (y - ay) * dy) / max(dx * dx + dy * dy, 1e-300)
        t = min(1.0, max(0.0, t))
        return math.hypot(ax + t * dx - x, ay + t * dy - y)
    cx, cy, r = piece["center"]["x_m"], piece["center"]["y_m"], piece["radius_m"]
    a0, sweep = piece["start_angle_rad"], piece["sweep_rad"]
    angle = math.atan2(y - cy, x - cx)
    # Is the angle inside the swept range (either sense)?
    rel = (angle - a0) % (2 * math.pi) if sweep >= 0 else (a0 - angle) % (2 * math.pi)
    if abs(sweep) >= 2 * math.pi or rel <= abs(sweep):
        return abs(math.hypot(x - cx, y - cy) - r)
    ends = [a0, a0 + sweep]
    return min(math.hypot(cx + r * math.cos(a) - x, cy + r * math.sin(a) - y) for a in ends)


def uav_altitude(scenario, uav_id):
    spec = next(u for u in scenario["uavs"] if u["uav_id"] == uav_id)
    return spec.get("altitude_m", scenario.get("default_altitude_m", 100.0))


def check_plan_structure(plan, name):
    """The .plan fields QGroundControl's plan file format documents, with their types."""
    number = (int, float)
    expect(plan.get("fileType") == "Plan", f"{name}: fileType")
    expect(plan.get("version") == 1, f"{name}: version")
    expect(isinstance(plan.get("groundStation"), str), f"{name}: groundStation")
    m = plan.get("mission")
    expect(isinstance(m, dict) and m.get("version") == 2, f"{name}: mission.version")
    for key in ("firmwareType", "vehicleType", "globalPlanAltitudeMode"):
        expect(isinstance(m.get(key), int), f"{name}: mission.{key}")
    expect(m["vehicleType"] == 1, f"{name}: fixed wing")
    for key in ("cruiseSpeed", "hoverSpeed"):
        expect(isinstance(m.get(key), number) and m[key] > 0, f"{name}: mission.{key}")
    home = m.get("plannedHomePosition")
    expect(
        isinstance(home, list) and len(home) == 3 and all(isinstance(v, number) for v in home),
        f"{name}: plannedHomePosition",
    )
    expect(-90 <= home[0] <= 90 and -180 <= home[1] <= 180, f"{name}: home range")
    items = m.get("items")
    expect(isinstance(items, list) and items, f"{name}: mission.items")
    for i, item in enumerate(items):
        where = f"{name}: items[{i}]"
        expect(item.get("type") == "SimpleItem", f"{where}.type")
        expect(isinstance(item.get("autoContinue"), bool), f"{where}.autoContinue")
        for key in ("command", "frame", "doJumpId"):
            expect(isinstance(item.get(key), int), f"{where}.{key}")
        expect(item["doJumpId"] == i + 1, f"{where}.doJumpId")
        params = item.get("params")
        expect(
            isinstance(params, list)
            and len(params) == 7
            and all(p is None or isinstance(p, number) for p in params),
            f"{where}.params",
        )
        if item["frame"] == 3:
            expect(isinstance(item.get("Altitude"), number), f"{where}.Altitude")
            expect(item.get("AltitudeMode") == 1, f"{where}.AltitudeMode")
            expect("AMSLAltAboveTerrain" in item, f"{where}.AMSLAltAboveTerrain")
            expect(item["Altitude"] == params[6], f"{where}: Altitude is param 7")
            expect(-90 <= params[4] <= 90 and -180 <= params[5] <= 180, f"{where}: position")
    fence = plan.get("geoFence")
    expect(isinstance(fence, dict) and fence.get("version") == 2, f"{name}: geoFence.version")
    for c in fence.get("circles", []):
        expect(c.get("version") == 1 and c.get("inclusion") is False, f"{name}: circle")
        expect(len(c["circle"]["center"]) == 2 and c["circle"]["radius"] > 0, f"{name}: circle")
    for p in fence.get("polygons", []):
        expect(p.get("version") == 1 and p.get("inclusion") is False, f"{name}: polygon")
        expect(
            len(p["polygon"]) >= 3 and all(len(v) == 2 for v in p["polygon"]),
            f"{name}: polygon vertices",
        )
    rally = plan.get("rallyPoints")
    expect(isinstance(rally, dict) and rally.get("version") == 2, f"{name}: rallyPoints")


def check_items_against_report(items, report, uav, frame, name):
    """Items as (command, frame, [p1..p7]) in mission order, against the report."""
    scenario = report["scenario"]["scenario"]
    altitude = uav_altitude(scenario, uav["uav_id"])
    start = frame.to_geodetic(uav["start"]["x_m"], uav["start"]["y_m"])
    rendezvous = frame.to_geodetic(uav["rendezvous"]["x_m"], uav["rendezvous"]["y_m"])
    commands = [c for c, _, _ in items]
    expect(commands[0] == NAV_TAKEOFF, f"{name}: take-off first")
    expect(abs(items[0][2][4] - start[0]) < DEG_TOL, f"{name}: take-off latitude")
    expect(abs(items[0][2][5] - start[1]) < DEG_TOL, f"{name}: take-off longitude")
    expect(commands[1] == DO_CHANGE_SPEED, f"{name}: speed second")
    expect(
        abs(items[1][2][1] - uav["speed_profile"][0]["speed_mps"]) < 1e-9, f"{name}: speed"
    )
    expect(commands[-1] == NAV_WAYPOINT, f"{name}: waypoint last")
    expect(abs(items[-1][2][4] - rendezvous[0]) < DEG_TOL, f"{name}: rendezvous latitude")
    expect(abs(items[-1][2][5] - rendezvous[1]) < DEG_TOL, f"{name}: rendezvous longitude")
    changes = sum(
        1
        for a, b in zip(uav["speed_profile"], uav["speed_profile"][1:])
        if a["speed_mps"] != b["speed_mps"]
    )
    expect(commands.count(DO_CHANGE_SPEED) == 1 + changes, f"{name}: speed changes")
    maneuver = uav["maneuver"]
    loiters = [p for c, _, p in items if c == NAV_LOITER_TURNS]
    if maneuver["kind"] == "circling":
        expect(len(loiters) == 1, f"{name}: one loiter")
        p = loiters[0]
        expect(p[0] == maneuver["loops"], f"{name}: loiter turns")
        signed = maneuver["radius_m"] if maneuver["direction"] == "right" else -maneuver["radius_m"]
        expect(p[2] == signed, f"{name}: loiter radius sign (positive clockwise)")
        loop = next(
            x for x in uav["path"] if x["kind"] == "arc" and abs(x["sweep_rad"]) >= 2 * math.pi
        )
        centre = frame.to_geodetic(loop["center"]["x_m"], loop["center"]["y_m"])
        expect(abs(p[4] - centre[0]) < DEG_TOL and abs(p[5] - centre[1]) < DEG_TOL, f"{name}: loiter centre")
    else:
        expect(not loiters, f"{name}: no loiter without circling")
    for i, (c, f, p) in enumerate(items):
        if c in (NAV_WAYPOINT, NAV_TAKEOFF, NAV_LOITER_TURNS):
            expect(f == 3 and p[6] == altitude, f"{name}: item {i} altitude {p[6]} != {altitude}")
        if c == NAV_WAYPOINT:
            x, y = frame.to_local(p[4], p[5])
            d = min(distance_to_piece(x, y, piece) for piece in uav["path"])
            expect(d < ON_PATH_TOL_M, f"{name}: waypoint {i} is {d:.4f} m off the path")
    return commands


def check_wpl(path, plan, report, uav, frame):
    loader = mavwp.MAVWPLoader()
    count = loader.load(str(path))
    plan_items = plan["mission"]["items"]
    expect(count == len(plan_items) + 1, f"{path.name}: mavwp read {count} rows")
    home = loader.wp(0)
    start = frame.to_geodetic(uav["start"]["x_m"], uav["start"]["y_m"])
    expect(home.seq == 0 and home.command == NAV_WAYPOINT, f"{path.name}: home row")
    expect(abs(home.x - start[0]) < DEG_TOL and abs(home.y - start[1]) < DEG_TOL, f"{path.name}: home")
    items = []
    for i in range(1, count):
        w = loader.wp(i)
        json_item = plan_items[i - 1]
        params = [w.param1, w.param2, w.param3, w.param4, w.x, w.y, w.z]
        expect(w.command == json_item["command"], f"{path.name}: row {i} command")
        expect(w.frame == json_item["frame"], f"{path.name}: row {i} frame")
        for k, (a, b) in enumerate(zip(params, json_item["params"])):
            tol = DEG_TOL if k in (4, 5) else 1e-9 * max(1.0, abs(b))
            expect(abs(a - b) <= tol, f"{path.name}: row {i} param {k + 1}: {a} vs {b}")
        items.append((w.command, w.frame, params))
    commands = check_items_against_report(items, report, uav, frame, path.name)
    return count, commands


class Heartbeat:
    """A fixed-wing PX4 autopilot's heartbeat on UDP, for MAVSDK to discover a system."""

    def __init__(self, port):
        # System 1, component 1: MAV_COMP_ID_AUTOPILOT1, what MAVSDK looks for.
        self.link = mavutil.mavlink_connection(
            f"udpout:127.0.0.1:{port}", source_system=1, source_component=1
        )
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self.run, daemon=True)
        self.thread.start()

    def run(self):
        while not self.stop.is_set():
            self.link.mav.heartbeat_send(
                mavutil.mavlink.MAV_TYPE_FIXED_WING,
                mavutil.mavlink.MAV_AUTOPILOT_PX4,
                0,
                0,
                mavutil.mavlink.MAV_STATE_STANDBY,
            )
            time.sleep(0.2)

    def close(self):
        self.stop.set()
        self.thread.join()


def quiet_mavsdk_log(level, message, file, line):
    """MAVSDK's debug and info lines (discoveries) are dropped; warnings and errors shown."""
    if level >= LogLevel.WARN:
        print(f"MAVSDK {level.name}: {message} ({file}:{line})", file=sys.stderr)
    return True


def free_udp_port():
    """A UDP port on localhost that nothing uses now (so parallel runs do not meet)."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def mavsdk_mission_raw():
    log_subscribe(quiet_mavsdk_log)
    port = free_udp_port()
    heartbeat = Heartbeat(port)
    sdk = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
    result = sdk.add_any_connection(f"udpin://127.0.0.1:{port}")
    expect(int(result) == 0, f"MAVSDK could not listen on UDP {port}: {result}")
    system = sdk.first_autopilot(15.0)
    expect(system is not None, "MAVSDK found no autopilot (the heartbeat did not arrive)")
    return sdk, heartbeat, MissionRaw(system)


def check_mavsdk(mission_raw, path, plan, report):
    data = mission_raw.import_qgroundcontrol_mission(str(path))
    items = plan["mission"]["items"]
    expect(len(data.mission_items) == len(items), f"{path.name}: MAVSDK read {len(data.mission_items)} items")
    for mi, item in zip(data.mission_items, items):
        expect(mi.command == item["command"] and mi.frame == item["frame"], f"{path.name}: item {mi.seq}")
        if item["frame"] == 3:
            expect(mi.x == round(item["params"][4] * 1e7), f"{path.name}: item {mi.seq} latitude")
            expect(mi.y == round(item["params"][5] * 1e7), f"{path.name}: item {mi.seq} longitude")
            expect(abs(mi.z - item["params"][6]) < 1e-3, f"{path.name}: item {mi.seq} altitude")
    fence = plan["geoFence"]
    threats = report["scenario"]["scenario"]["threats"]
    circles = sum(1 for t in threats if "Circle" in t)
    expect(len(fence["circles"]) == circles, f"{path.name}: circles")
    vertices = sum(len(p["polygon"]) for p in fence["polygons"])
    expect(len(data.geofence_items) == vertices + circles, f"{path.name}: MAVSDK fence items")
    # MAV_CMD_NAV_FENCE_POLYGON_VERTEX_EXCLUSION 5002, MAV_CMD_NAV_FENCE_CIRCLE_EXCLUSION 5004.
    kinds = [g.command for g in data.geofence_items]
    expect(kinds.count(5002) == vertices and kinds.count(5004) == circles, f"{path.name}: fence kinds")
    return len(data.mission_items), len(data.geofence_items)


def check_geojson(path, report, frame):
    with open(path) as f:
        collection = geojson.load(f)
    expect(collection.is_valid, f"{path.name}: geojson says {collection.errors()}")
    expect("clockwise from north" in collection["heading_convention"], f"{path.name}: convention")
    kinds = {}
    for feature in collection["features"]:
        expect(feature.is_valid, f"{path.name}: feature {feature['properties']}: {feature.errors()}")
        kind = feature["properties"]["kind"]
        kinds[kind] = kinds.get(kind, 0) + 1
    scenario = report["scenario"]["scenario"]
    n = len(report["uavs"])
    expected = {
        "threat": len(scenario["threats"]),
        "path": n,
        "start": n,
        "rendezvous": n,
        "target": len(scenario["targets"]),
    }
    expect(kinds == expected, f"{path.name}: {kinds} != {expected}")
    # The geojson package rounds coordinates to 6 decimals as it reads; compare the text's.
    raw = json.loads(path.read_text())
    target = next(x for x in raw["features"] if x["properties"]["kind"] == "target")
    lon, lat = target["geometry"]["coordinates"]
    want = frame.to_geodetic(*scenario["targets"][0]["position_m"])
    expect(abs(lat - want[0]) < DEG_TOL and abs(lon - want[1]) < DEG_TOL, f"{path.name}: longitude first")
    return kinds


def check_kml(path, report):
    k = fastkml.KML.parse(str(path), strict=True, validate=True)
    documents = list(k.features)
    expect(len(documents) == 1, f"{path.name}: one Document")
    folders = {f.name: f.features for f in documents[0].features}
    scenario = report["scenario"]["scenario"]
    n = len(report["uavs"])
    expected = {
        "Threats": (len(scenario["threats"]), "Polygon"),
        "Paths": (n, "LineString"),
        "Starts": (n, "Point"),
        "Rendezvous points": (n, "Point"),
        "Targets": (len(scenario["targets"]), "Point"),
    }
    expect(set(folders) == set(expected), f"{path.name}: folders {sorted(folders)}")
    counts = {}
    for name, (count, geometry) in expected.items():
        placemarks = folders[name]
        expect(len(placemarks) == count, f"{path.name}: {name}: {len(placemarks)} != {count}")
        expect(all(p.geometry.geom_type == geometry for p in placemarks), f"{path.name}: {name} geometry")
        counts[name] = len(placemarks)
    expect(len(documents[0].styles) == n + 2, f"{path.name}: styles")
    return counts


def check_dir(directory, mission_raw):
    report = json.loads((directory / "report.json").read_text())
    origin = report["scenario"]["scenario"].get("origin")
    expect(origin is not None, f"{directory}: the scenario has no origin")
    frame = Frame(origin)
    print(f"{directory.name} ({report['scenario']['scenario']['name']}):")
    for uav in report["uavs"]:
        stem = "".join(c if c.isalnum() or c in "-_" else "_" for c in uav["uav_id"])
        plan_path = directory / f"{stem}.plan"
        plan = json.loads(plan_path.read_text())
        check_plan_structure(plan, plan_path.name)
        rows, commands = check_wpl(directory / f"{stem}.waypoints", plan, report, uav, frame)
        items, fence = check_mavsdk(mission_raw, plan_path, plan, report)
        counts = {c: commands.count(c) for c in sorted(set(commands))}
        print(
            f"  {uav['uav_id']}: mavwp {rows} rows (home + {rows - 1} items, commands {counts}); "
            f"MAVSDK {items} mission items, {fence} geofence items; .plan structure ok"
        )
    kinds = check_geojson(directory / "mission.geojson", report, frame)
    print(f"  mission.geojson: geojson valid, features {kinds}")
    counts = check_kml(directory / "mission.kml", report)
    print(f"  mission.kml: fastkml parsed and schema-validated, placemarks {counts}")


def main():
    directories = [Path(a) for a in sys.argv[1:]]
    if not directories:
        print(__doc__)
        return 2
    packages = ("pymavlink", "mavsdk", "geojson", "fastkml", "lxml", "pymap3d")
    print("loaders:", ", ".join(f"{p} {version(p)}" for p in packages))
    try:
        sdk, heartbeat, mission_raw = mavsdk_mission_raw()
    except Mismatch as e:
        print(f"loaders: FAILED: {e}", file=sys.stderr)
        return 1
    print(f"MAVSDK {sdk.version()} in process, connected to a heartbeat autopilot")
    try:
        for directory in directories:
            check_dir(directory, mission_raw)
    except Mismatch as e:
        print(f"loaders: FAILED: {e}", file=sys.stderr)
        return 1
    finally:
        heartbeat.close()
        del sdk
    print("loaders: every export loaded and matched the report")
    return 0


if __name__ == "__main__":
    sys.exit(main())
