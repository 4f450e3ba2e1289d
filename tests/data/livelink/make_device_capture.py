#!/usr/bin/env python3
"""Writes device_convention.csv: a small Live Link Face capture that follows the
iPhone's own conventions as measured on two real captures (issue #15), NOT
written by palpebra's exporter.

The device's conventions, from the correlations over the real captures:
  LeftEyePitch  with EyeLookDownLeft   +1.00   -> pitch + is down
  RightEyePitch with EyeLookDownRight  +1.00
  LeftEyeYaw    with EyeLookInLeft     +0.98   -> yaw + turns both eyes toward the
  RightEyeYaw   with EyeLookInRight    -0.97      subject's right: left eye in,
  LeftEyeYaw    with RightEyeYaw       +0.98      right eye out
  LeftEyePitch  with EyeBlinkLeft      +0.84   -> the eyes read as turning down
                                                  during a blink (the blink dip)
("Left" is the face's own left, "in" toward the nose.)

The clip: 150 frames at 60 fps (2.5 s). The eyes look down and up (pitch from
-11 to +17 degrees, + down, mostly down as when reading) and sweep left and
right (yaw +-18 degrees, the eyes converged by 2 degrees: the left eye turned in
by 1, the right eye in by 1). One blink at t = 1.2 s (EyeBlink peaks at 0.95,
over 0.5 for about 100 ms) with the device's dip: the reported pitch goes 9
degrees further down in proportion to the closure. Each eyeLook* curve is its
rotation's component toward it over a 30 degree full scale, clamped to [0, 1],
plus a deterministic +-0.01 jitter (a linear congruential generator, seed 15),
as ARKit's curves are never exactly zero. Numbers have 6 decimals, as in real
files. The head columns hold a steady small head pose; the other curves are 0
except a little JawOpen.

Run: python3 make_device_capture.py > device_convention.csv
"""
import math

COLUMNS = [
    "EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft", "EyeSquintLeft",
    "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight", "EyeLookOutRight", "EyeLookUpRight",
    "EyeSquintRight", "EyeWideRight", "JawForward", "JawRight", "JawLeft", "JawOpen", "MouthClose", "MouthFunnel",
    "MouthPucker", "MouthRight", "MouthLeft", "MouthSmileLeft", "MouthSmileRight", "MouthFrownLeft",
    "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight", "MouthStretchLeft", "MouthStretchRight",
    "MouthRollLower", "MouthRollUpper", "MouthShrugLower", "MouthShrugUpper", "MouthPressLeft", "MouthPressRight",
    "MouthLowerDownLeft", "MouthLowerDownRight", "MouthUpperUpLeft", "MouthUpperUpRight", "BrowDownLeft",
    "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight", "CheekPuff", "CheekSquintLeft",
    "CheekSquintRight", "NoseSneerLeft", "NoseSneerRight", "TongueOut", "HeadYaw", "HeadPitch", "HeadRoll",
    "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw", "RightEyePitch", "RightEyeRoll"]

FPS, FRAMES, FULL_SCALE_DEG = 60, 150, 30.0
state = 15


def jitter():
    global state
    state = (1103515245 * state + 12345) % 2**31
    return (state / 2**31 - 0.5) * 0.02


def curve(angle_toward_deg):
    return min(1.0, max(0.0, angle_toward_deg / FULL_SCALE_DEG + jitter()))


print("Timecode,BlendShapeCount," + ",".join(COLUMNS))
start = (14 * 3600 + 3 * 60 + 27) * FPS + 10  # 14:03:27:10
for i in range(FRAMES):
    t = i / FPS
    blink = 0.95 * math.exp(-((t - 1.2) / 0.06) ** 2)
    pitch_down = 14 * math.sin(2 * math.pi * 0.4 * t) + 3 + 9 * blink  # device: + down, with the dip
    yaw_right = 18 * math.sin(2 * math.pi * 0.3 * t + 0.5)  # device: + toward the subject's right
    yaw_l, yaw_r = yaw_right + 1, yaw_right - 1  # converged: each eye turned 1 degree toward the nose
    v = dict.fromkeys(COLUMNS, 0.0)
    v["EyeBlinkLeft"], v["EyeBlinkRight"] = blink, blink * 0.97
    for side, yaw in (("Left", yaw_l), ("Right", yaw_r)):
        toward_nose = yaw if side == "Left" else -yaw  # the left eye's nose side is the subject's right
        v["EyeLookDown" + side] = curve(pitch_down)
        v["EyeLookUp" + side] = curve(-pitch_down)
        v["EyeLookIn" + side] = curve(toward_nose)
        v["EyeLookOut" + side] = curve(-toward_nose)
        v[side + "EyeYaw"] = math.radians(yaw)
        v[side + "EyePitch"] = math.radians(pitch_down)
    v["JawOpen"] = 0.05 + 0.03 * math.sin(2 * math.pi * t)
    v["HeadYaw"], v["HeadPitch"], v["HeadRoll"] = 0.031, -0.052, 0.012
    f = start + i
    tc = "%02d:%02d:%02d:%02d.%03d" % (f // FPS // 3600, f // FPS // 60 % 60, f // FPS % 60, f % FPS, 312)
    print(tc + ",61," + ",".join("%.6f" % v[c] for c in COLUMNS))
