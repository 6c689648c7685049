"""Measurement analysis: load-cell recordings, finger measurements, indentation curves."""

from .features import StrokeFeatures, stroke_features
from .finger_profile import InkpadFit, RidgeGeometry, fit_inkpad, ridge_geometry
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
    strokes_in_direction,
)

__all__ = [
    "AnalysisOptions", "IndentationResult", "InkpadFit", "MeasurementFileError",
    "ReaderOptions", "Recording", "RecordingAnalysis", "RepeatTrend", "RidgeGeometry",
    "SimulatedRecording", "StrokeFeatures", "StrokeResult", "StrokeTruth", "analyze_indentation",
    "analyze_recording", "fit_inkpad", "friction_signal", "population_sd",
    "read_recording", "repeat_trend", "ridge_geometry", "simulate_recording",
    "stroke_features", "strokes_in_direction", "write_recording",
]
