"""nbgrader's configuration in the instructor's lab (its terminal's nbgrader commands find it on
JUPYTER_CONFIG_PATH): the kernel it starts talks over a local socket (IPC) instead of TCP, so
the kernel has no plain-text network port and prints no warning about one."""

c = get_config()  # noqa: F821  (provided by traitlets when nbgrader loads this file)
c.KernelManager.transport = "ipc"
