"""``python -m api [--host H] [--port P]``: serve the API with uvicorn."""

from __future__ import annotations

import argparse


def main(argv: list[str] | None = None) -> None:
    import uvicorn

    ap = argparse.ArgumentParser(prog="python -m api")
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=8000)
    ap.add_argument("--workers", type=int, default=1)
    a = ap.parse_args(argv)
    uvicorn.run("api.main:app", host=a.host, port=a.port, workers=a.workers,
                proxy_headers=True, log_level="info")


if __name__ == "__main__":
    main()
