#!/usr/bin/env python3
"""Writes the crop tests' two scenes, the shipped Cornell box (FL11) at
WIDTH x HEIGHT: whole.json without a crop and crop.json with the crop
[X0, Y0, X1, Y1], both measuring CIE 1931 XYZ and the five alpha-opic
channels (extra sensor layers), mesh paths absolute.
  crop_scenes.py DATA_DIR OUT_DIR WIDTH HEIGHT X0 Y0 X1 Y1"""
import json
import sys
from pathlib import Path

data, out = Path(sys.argv[1]).resolve(), Path(sys.argv[2])
width, height, *crop = map(int, sys.argv[3:9])
scene = json.loads((data / "scenes" / "cornell-fl11.json").read_text())
for shape in scene["shapes"]:
    if "file" in shape:
        shape["file"] = str(data / "scenes" / shape["file"])
scene["camera"]["resolution"] = [width, height]
scene["camera"]["sensor"] = ["CIE1931-2", "alpha-opic"]
(out / "whole.json").write_text(json.dumps(scene, indent=1))
scene["camera"]["crop"] = crop
(out / "crop.json").write_text(json.dumps(scene, indent=1))
