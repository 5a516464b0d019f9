"""Figures. Field conventions: Bode gain linear on log axes, phase in degrees,
frequency in rad/s with the 12 OMCT frequencies marked; angles in degrees."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_trim(analytic, numeric, path):
    """Trim controls, pitch and a1 against mu, both methods (reference Fig. 3-7)."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for points, style in ((analytic, "--"), (numeric, "-")):
        mu = [p.mu for p in points]
        label = points[0].method
        axes[0].plot(mu, np.degrees([p.theta0_rad for p in points]), "C0" + style, label=f"theta0 ({label})")
        axes[0].plot(mu, np.degrees([p.theta1c_rad for p in points]), "C1" + style, label=f"theta1c ({label})")
        axes[0].plot(mu, np.degrees([p.a1_rad for p in points]), "C2" + style, label=f"a1 ({label})")
        axes[1].plot(mu, np.degrees([p.pitch_rad for p in points]), "C3" + style, label=f"pitch ({label})")
    for ax, title in zip(axes, ("Controls and flapping", "Trim pitch attitude")):
        ax.set_xlabel("advance ratio mu [-]")
        ax.set_ylabel("angle [deg]")
        ax.set_title(title)
        ax.grid(True)
        ax.legend(fontsize=8)
    return _save(fig, path)


def plot_eigenvalues(results, path):
    """Eigenvalues against speed in the complex plane (reference Fig. 3-10)."""
    fig, ax = plt.subplots(figsize=(6, 5))
    speeds = [r["speed_m_s"] for r in results]
    cmap = plt.get_cmap("viridis")
    markers = {"phugoid": "o", "pitch subsidence": "s", "heave subsidence": "^"}
    for r in results:
        colour = cmap(r["speed_m_s"] / max(max(speeds), 1e-9))
        for mode in r["modes"]:
            re, im = mode["eigenvalue"]
            marker = markers.get(mode["mode"], "x")
            ax.plot([re, re], [im, -im], marker, color=colour, linestyle="none")
    for name, marker in markers.items():
        ax.plot([], [], marker, color="k", linestyle="none", label=name)
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel("real [1/s]")
    ax.set_ylabel("imaginary [rad/s]")
    ax.set_title(f"Eigenvalues, {min(speeds):g}-{max(speeds):g} m/s (dark to light)")
    ax.grid(True)
    ax.legend()
    return _save(fig, path)


def plot_cyclic_block(response, path):
    """Linear vs nonlinear response to a cyclic block from hover (reference Fig. 3-11)."""
    fig, axes = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    t = response["time"]
    axes[0].plot(t, np.degrees(response["theta1c"]))
    axes[0].set_ylabel("theta1c [deg]")
    for key, style in (("nonlinear", "-"), ("linear", "--")):
        axes[1].plot(t, response[key]["u"], style, label=key)
        axes[2].plot(t, np.degrees(response[key]["theta"]), style, label=key)
    axes[1].set_ylabel("u [m/s]")
    axes[2].set_ylabel("pitch [deg]")
    axes[2].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True)
    axes[1].legend()
    return _save(fig, path)


def plot_motion_space(geometry, path, points=161):
    """Operational motion space in the surge-heave and surge-pitch planes (reference Fig. 4-6)."""
    from .cueing.hexapod import actuator_lengths

    def feasible(poses):
        lengths = actuator_lengths(geometry, poses)
        return np.all((lengths >= geometry.min_operational_length)
                      & (lengths <= geometry.max_operational_length), axis=-1)

    surge = np.linspace(-1.5, 1.5, points)
    heave = np.linspace(-1.0, 1.0, points)
    pitch = np.radians(np.linspace(-40, 40, points))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
    for ax, other, label, index, scale in ((axes[0], heave, "heave z [m] (down +)", 2, 1.0),
                                           (axes[1], pitch, "pitch [deg]", 4, 180 / np.pi)):
        xx, yy = np.meshgrid(surge, other)
        poses = np.zeros(xx.shape + (6,))
        poses[..., 0], poses[..., index] = xx, yy
        ax.contourf(xx, yy * scale, feasible(poses).astype(float), levels=[0.5, 1.5], colors=["#8fd18f"])
        ax.contour(xx, yy * scale, feasible(poses).astype(float), levels=[0.5], colors="g")
        ax.set_xlabel("surge x [m]")
        ax.set_ylabel(label)
        ax.grid(True)
    axes[0].set_title("Surge-heave, operational stroke")
    axes[1].set_title("Surge-pitch, operational stroke")
    return _save(fig, path)
