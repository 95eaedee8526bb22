"""KML 2.2 for Google Earth: the trajectory as a 3-D line with absolute altitudes, event placemarks, the
landing point, and dispersion ellipses as polygons on the ground."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from rocketsim_cli.io.atomic import atomic_write_text

NS = "http://www.opengis.net/kml/2.2"


def _doc(name):
    ET.register_namespace("", NS)
    kml = ET.Element(f"{{{NS}}}kml")
    doc = ET.SubElement(kml, f"{{{NS}}}Document")
    ET.SubElement(doc, f"{{{NS}}}name").text = name
    return kml, doc


def _placemark(doc, name, lon, lat, alt=None):
    pm = ET.SubElement(doc, f"{{{NS}}}Placemark")
    ET.SubElement(pm, f"{{{NS}}}name").text = name
    pt = ET.SubElement(pm, f"{{{NS}}}Point")
    if alt is not None:
        ET.SubElement(pt, f"{{{NS}}}altitudeMode").text = "absolute"
        ET.SubElement(pt, f"{{{NS}}}coordinates").text = f"{lon:.9f},{lat:.9f},{alt:.3f}"
    else:
        ET.SubElement(pt, f"{{{NS}}}coordinates").text = f"{lon:.9f},{lat:.9f}"


def flight_kml(result) -> str:
    s = result.series
    kml, doc = _doc(result.name)
    pm = ET.SubElement(doc, f"{{{NS}}}Placemark")
    ET.SubElement(pm, f"{{{NS}}}name").text = "trajectory"
    ls = ET.SubElement(pm, f"{{{NS}}}LineString")
    ET.SubElement(ls, f"{{{NS}}}altitudeMode").text = "absolute"
    step = max(1, len(s["time"]) // 5000)
    coords = " ".join(f"{lo:.9f},{la:.9f},{al:.3f}" for lo, la, al in
                      zip(s["longitude"][::step], s["latitude"][::step], s["altitude_msl"][::step]))
    ET.SubElement(ls, f"{{{NS}}}coordinates").text = coords
    for e in result.events:
        i = int(np.clip(np.searchsorted(s["time"], e.time_s), 0, len(s["time"]) - 1))
        _placemark(doc, f"{e.name} ({e.time_s:.2f} s)", s["longitude"][i], s["latitude"][i], s["altitude_msl"][i])
    _placemark(doc, "launch site", s["longitude"][0], s["latitude"][0])
    _placemark(doc, "landing", s["longitude"][-1], s["latitude"][-1])
    for body in result.bodies:  # the parts it dropped: their paths and impact points
        b = body.series
        if not len(b["time"]):
            continue
        pm = ET.SubElement(doc, f"{{{NS}}}Placemark")
        ET.SubElement(pm, f"{{{NS}}}name").text = f"{body.name} trajectory"
        ls = ET.SubElement(pm, f"{{{NS}}}LineString")
        ET.SubElement(ls, f"{{{NS}}}altitudeMode").text = "absolute"
        step = max(1, len(b["time"]) // 2000)
        ET.SubElement(ls, f"{{{NS}}}coordinates").text = " ".join(
            f"{lo:.9f},{la:.9f},{al:.3f}" for lo, la, al in
            zip(b["longitude"][::step], b["latitude"][::step], b["altitude_msl"][::step]))
        _placemark(doc, f"{body.name} landing" if body.complete else f"{body.name} end", b["longitude"][-1],
                   b["latitude"][-1])
    return ET.tostring(kml, encoding="unicode", xml_declaration=True)


def dispersion_kml(name, statistics, site) -> str:
    from rocketsim_cli.dispersion.stats import ellipse_polygon
    from rocketsim_cli.environment.earth import enu_to_geodetic

    kml, doc = _doc(name)
    # the ellipses as outlines (KML's default polygon is filled white, which hides the map and the inner ones):
    # 90 % blue, 95 % green, 99 % red, the dropped parts' 95 % orange (aabbggrr)
    styles = {0.90: "ffb4771f", 0.95: "ff2ca02c", 0.99: "ff2827d6", "part": "ff0e7fff"}
    for key, color in styles.items():
        st = ET.SubElement(doc, f"{{{NS}}}Style", id=f"ellipse{key}".replace(".", "_"))
        ls = ET.SubElement(st, f"{{{NS}}}LineStyle")
        ET.SubElement(ls, f"{{{NS}}}color").text = color
        ET.SubElement(ls, f"{{{NS}}}width").text = "2"
        ET.SubElement(ET.SubElement(st, f"{{{NS}}}PolyStyle"), f"{{{NS}}}fill").text = "0"
    ellipses = [("", e) for e in statistics["landing"].get("ellipses", [])]
    for body in statistics.get("bodies", []):  # the parts the rocket drops: their 95 % ellipses
        ellipses += [(f"{body['name']}: ", e) for e in body["landing"].get("ellipses", [])
                     if abs(e["level"] - 0.95) < 1e-9]
    for label, e in ellipses:
        poly = ellipse_polygon(e)
        lat, lon, _ = enu_to_geodetic(poly[:, 0], poly[:, 1], np.zeros(len(poly)), site["latitude_deg"],
                                      site["longitude_deg"], site["altitude_m"])
        pm = ET.SubElement(doc, f"{{{NS}}}Placemark")
        ET.SubElement(pm, f"{{{NS}}}name").text = f"{label}{e['level'] * 100:.0f} % landing ellipse"
        key = "part" if label else min((k for k in styles if k != "part"), key=lambda k: abs(k - e["level"]))
        ET.SubElement(pm, f"{{{NS}}}styleUrl").text = "#" + f"ellipse{key}".replace(".", "_")
        pg = ET.SubElement(pm, f"{{{NS}}}Polygon")
        ET.SubElement(pg, f"{{{NS}}}altitudeMode").text = "clampToGround"
        ring = ET.SubElement(ET.SubElement(pg, f"{{{NS}}}outerBoundaryIs"), f"{{{NS}}}LinearRing")
        ET.SubElement(ring, f"{{{NS}}}coordinates").text = " ".join(f"{lo:.9f},{la:.9f}" for lo, la in zip(lon, lat))
    _placemark(doc, "launch site", site["longitude_deg"], site["latitude_deg"])
    land = statistics["landing"]
    if "mean_east_m" in land:
        lat, lon, _ = enu_to_geodetic(land["mean_east_m"], land["mean_north_m"], 0.0, site["latitude_deg"],
                                      site["longitude_deg"], site["altitude_m"])
        _placemark(doc, "mean landing point", float(lon), float(lat))
    return ET.tostring(kml, encoding="unicode", xml_declaration=True)


def write_kml(text: str, path) -> None:
    atomic_write_text(path, text)
