"""Where and on what a table was made: the CPU model and core count of this machine.

One reader of /proc/cpuinfo for every script (it used to be copied into four of them); the
provenance of a *run* is its provenance.json (scripts/docs_gen.py, `provenance(run_dir)`).
"""
import os
import platform


def cpu_model(default="?"):
    """The CPU's model name from /proc/cpuinfo (its first "model name" line), else default."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return default


def machine():
    """"CPU, N cores": the form of the analysis tables."""
    return f"{cpu_model()}, {os.cpu_count()} cores"


def machine_with_host(style="colon", default="?"):
    """The host name, the CPU, the cores and the kernel, as the validation pages write it:
    style "colon": "host: CPU, N cores, Linux R"; "paren": "host (CPU, N cores, Linux R)"."""
    cpu = cpu_model(default)
    if style == "colon":
        return f"{platform.node()}: {cpu}, {os.cpu_count()} cores, Linux {platform.release()}"
    return (f"{platform.node()} ({cpu}, {os.cpu_count()} cores, {platform.system()} "
            f"{platform.release()})")
