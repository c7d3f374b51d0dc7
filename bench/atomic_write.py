"""Atomic output files for the benchmark: write to a unique temporary file in the target's folder,
then os.replace it over the target, so an interrupted run (Ctrl-C, kill, full disk) leaves the old
file or the complete new one, never a truncated CSV/JSON/PNG that a later step trusts."""
import contextlib
import os
import tempfile


@contextlib.contextmanager
def atomic_open(path, mode="w"):
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, temp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".tmp-", dir=folder)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(temp, 0o666 & ~umask)  # mkstemp makes it 0600; the result should read like any output
    try:
        with os.fdopen(fd, mode) as out:
            yield out
            out.flush()
            os.fsync(out.fileno())
        os.replace(temp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temp)
        raise


def atomic_savefig(fig, path, **kwargs):
    """matplotlib's savefig through atomic_open (the format is taken from the target's name)."""
    with atomic_open(path, "wb") as out:
        fig.savefig(out, format=os.path.splitext(path)[1].lstrip(".") or "png", **kwargs)


def atomic_imsave(path, image, **kwargs):
    """matplotlib.image.imsave through atomic_open."""
    import matplotlib.image as mpimg
    with atomic_open(path, "wb") as out:
        mpimg.imsave(out, image, format=os.path.splitext(path)[1].lstrip(".") or "png", **kwargs)
