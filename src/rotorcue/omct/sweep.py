"""Sensitivity sweeps: one OMCT per parameter value, in parallel.

Workers receive plain dicts (settings table, options) and rebuild the models
themselves, so the same job runs in local processes or on a Dask cluster.
"""

import math
from concurrent.futures import as_completed
from dataclasses import replace

from ..budget import check_workers
from ..cueing.parameters import from_table, valid_keys
from ..errors import RotorcueError, out_of_range
from ..progress import ProgressBar
from ..workers import kept_pool, process_pool
from .run import OmctBatch, analytic_batch, batch_chunk, run_omct
from .tailored_inputs import estimate_inputs
from .tailored_six import FITS as FITS_SIX
from .tailored_six import estimate_inputs_six, is_six_axis, run_tailored, run_tailored_six

AMPLITUDE = "amplitude"  # sweeps the input amplitude scale instead of an MCA setting
#: Sweep kinds of the tailored OMCT: the three-axis (longitudinal) and six-axis measurement.
TAILORED_KINDS = {"tailored": run_tailored, "tailored-six": run_tailored_six}


def tailored_options(trace, gravity, fit="spline", method="both"):
    """Sweep options of the tailored OMCT of one trace, its inputs estimated once: the
    three-axis tailored OMCT for a trace that moves pitch, surge and heave only (the
    reference's), the six-axis one for a trace that moves roll, yaw or sway."""
    if is_six_axis(trace, gravity):
        if fit not in FITS_SIX:
            raise out_of_range("fit", fit, " | ".join(FITS_SIX) + " (a six-axis trace)")
        return {"kind": "tailored-six", "inputs": estimate_inputs_six(trace, fit, gravity=gravity)[0], "method": method}
    return {"kind": "tailored", "inputs": estimate_inputs(trace, fit)[0], "method": method}


def _job(payload):
    """Worker: one OMCT (or tailored OMCT) for one value (top-level so it pickles)."""
    washout = from_table(payload["table"])
    options = dict(payload["options"])
    kind = options.pop("kind", "omct")
    if kind in TAILORED_KINDS:
        options.pop("amplitude_scale", None)
        rows = TAILORED_KINDS[kind](washout, **options)
    else:
        rows = run_omct(washout, **options)
    for row in rows:
        row["value"] = payload["value"]
    return payload["index"], rows


def sweep_payloads(washout, param, values, options):
    """Job dicts for :func:`_job`; validates the parameter name and every value."""
    if param != AMPLITUDE and param not in valid_keys(washout):
        raise RotorcueError(f"unknown sweep parameter {param!r}; valid: {AMPLITUDE!r} or {sorted(valid_keys(washout))}")
    values = list(values) if not isinstance(values, (str, bytes)) and hasattr(values, "__iter__") else [values]
    if not values:
        raise out_of_range("values", values, "one or more numbers")
    repeated = sorted({v for v in values if isinstance(v, (int, float)) and values.count(v) > 1})
    if repeated:
        raise out_of_range("values", repeated[0], "distinct values (it is given twice)")
    if options.get("kind", "omct") == "omct" and options.get("method", "both") != "analytic":
        from .definitions import load_signal_table
        from .run import check_time_domain

        table = load_signal_table()
        if options.get("settle_time") is not None:
            table = replace(table, settle_time=float(options["settle_time"]))
        check_time_domain(
            table, len(options.get("tests") or table.tests), "values", f"{len(values)} values", len(values)
        )
    payloads = []
    for index, value in enumerate(values):
        if not (isinstance(value, (int, float)) and math.isfinite(value)):
            raise out_of_range(param, value, "a finite number")
        opts = dict(options)
        if param == AMPLITUDE and opts.get("kind") in TAILORED_KINDS:
            raise RotorcueError("a tailored OMCT takes its amplitudes from the trace; sweep an MCA setting")
        if param == AMPLITUDE:
            opts["amplitude_scale"] = float(value) * opts.get("amplitude_scale", 1.0)
            table = washout.as_table()
        else:
            table = washout.with_overrides({param: value}).as_table()  # validates the value
        payloads.append({"index": index, "value": float(value), "table": table, "options": opts})
    return payloads


def _dask_client(address, timeout=10):
    """A client of the scheduler at ``address``, or one error line saying what is wrong with it."""
    try:
        from dask.distributed import Client
    except ImportError:
        raise RotorcueError("--dask needs the optional dependency: pip install 'rotorcue[dask]'") from None
    from distributed.comm import parse_address

    try:
        parse_address(address)
        if ":" not in address.split("://")[-1]:
            raise ValueError("no port")
    except (ValueError, TypeError):
        raise RotorcueError(
            f"--dask = {address!r} is not a scheduler address; valid: e.g. tcp://127.0.0.1:8786"
        ) from None
    try:
        return Client(address, timeout=timeout)
    except (OSError, TimeoutError) as exc:
        raise RotorcueError(
            f"--dask = {address!r}: no Dask scheduler answered within {timeout} s ({type(exc).__name__})"
        ) from None


def run_sweep(washout, param, values, dask=None, workers=None, progress=None, **options):
    """OMCT for each value of one parameter.

    Parameters
    ----------
    washout : WashoutParameters
    param : str
        ``"surge.omega_n"``-style MCA setting, or ``"amplitude"`` (input amplitude scale).
    values : sequence of float
    dask : str or distributed.Client, optional
        Scheduler address or client: run on that Dask cluster instead of local processes.
    workers : int, optional
        Local processes (default: CPU count; 1 runs in this process).
    progress : bool or None
        Progress bar on stderr (None: only on a terminal).
    **options
        Passed to :func:`rotorcue.omct.run.run_omct` (tests, method, ...), or with
        ``kind="tailored"`` and ``inputs=...`` to :func:`rotorcue.omct.tailored_six.run_tailored`.

    Returns
    -------
    list of dict
        The OMCT rows with a ``value`` key, in value order.
    """
    workers = check_workers(workers)
    payloads = sweep_payloads(washout, param, values, options)
    results = {}
    with ProgressBar(len(payloads), f"sweep {param}", show=progress) as bar:
        if dask is not None:
            from dask.distributed import as_completed as dask_completed

            client = dask if hasattr(dask, "submit") else _dask_client(dask)
            futures = client.map(_job, payloads, pure=False)
            for future in dask_completed(futures):
                index, rows = future.result()
                results[index] = rows
                bar.update()
            if client is not dask:
                client.close()
        elif workers <= 1 or len(payloads) == 1:
            for payload in payloads:
                index, rows = _job(payload)
                results[index] = rows
                bar.update()
        else:
            with process_pool(min(workers, len(payloads))) as pool:
                for future in as_completed([pool.submit(_job, p) for p in payloads]):
                    index, rows = future.result()
                    results[index] = rows
                    bar.update()
    return [row for index in sorted(results) for row in results[index]]


def _batch_job(payload):
    """Worker: the analytic OMCT of a chunk of settings (top-level so it pickles)."""
    return payload["start"], analytic_batch(payload["settings"], **payload["options"])


def analytic_sweep(settings, workers=None, chunk=None, progress=None, **options):
    """The analytic OMCT of many settings, vectorised in chunks and spread over local processes.

    Parameters
    ----------
    settings : sequence of WashoutParameters
    workers : int, optional
        Local processes (default: CPU count; 1 runs in this process).
    chunk : int, optional
        Settings per job, each job vectorised over its settings (default
        :func:`rotorcue.omct.run.batch_chunk`'s: 1,024, or 128 with a geometry).
    progress : bool or None
        Progress bar on stderr (None: only on a terminal).
    **options
        Passed to :func:`rotorcue.omct.run.analytic_batch` (tests, amplitude_scale, geometry, ...).

    Returns
    -------
    OmctBatch
        As :func:`rotorcue.omct.run.analytic_batch`, all settings in order.
    """
    settings = list(settings)
    chunk = batch_chunk(chunk, options.get("geometry"))
    workers = check_workers(workers)
    if workers <= 1 or len(settings) <= chunk:
        return analytic_batch(settings, chunk=chunk, **options)
    # The settings themselves are sent (pickled: 10,000 in 0.09 s there and back, where their
    # tables took 0.45 s to write and to check again, more than the 0.5 s the OMCT of them needs).
    payloads = [
        {"start": k, "settings": settings[k : k + chunk], "options": options} for k in range(0, len(settings), chunk)
    ]
    parts = {}
    with (
        ProgressBar(len(payloads), "analytic sweep", show=progress) as bar,
        kept_pool(min(workers, len(payloads))) as pool,
    ):
        for future in as_completed([pool.submit(_batch_job, p) for p in payloads]):
            start, part = future.result()
            parts[start] = part
            bar.update()
    return OmctBatch.joined([parts[k] for k in sorted(parts)])
