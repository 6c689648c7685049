"""Measurement analysis: load-cell recordings, finger measurements, indentation curves."""

from .finger_profile import (
    InkpadFit,
    RidgeGeometry,
    fit_inkpad,
    read_finger_file,
    ridge_geometry,
    write_finger_file,
)
from .indentation import IndentationResult, analyze_indentation
from .io import MeasurementFileError, ReaderOptions, Recording, read_recording, write_recording
from .simulate import SimulatedRecording, StrokeTruth, simulate_recording
from .stats import RepeatTrend, population_sd, repeat_trend
from .strokes import (
    AnalysisOptions,
    RecordingAnalysis,
    StrokeResult,
    analyze_recording,
    friction_signal,
)

__all__ = [
    "AnalysisOptions", "IndentationResult", "InkpadFit", "MeasurementFileError",
    "ReaderOptions", "Recording", "RecordingAnalysis", "RepeatTrend", "RidgeGeometry",
    "SimulatedRecording", "StrokeResult", "StrokeTruth", "analyze_indentation",
    "analyze_recording", "fit_inkpad", "friction_signal", "population_sd", "read_finger_file",
    "read_recording", "repeat_trend", "ridge_geometry", "simulate_recording",
    "write_finger_file", "write_recording",
]
