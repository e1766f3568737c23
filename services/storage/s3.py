"""S3-compatible storage through boto3 (production: MinIO, AWS S3; moto in tests)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any, BinaryIO

from ..settings import Settings
from .base import ObjectInfo, check_key


class S3Storage:
    """An S3-compatible bucket through boto3 (MinIO in docker-compose, moto in tests)."""

    kind = "s3"

    def __init__(self, settings: Settings) -> None:
        import boto3
        from botocore.config import Config

        secret = settings.s3_secret_access_key
        self.bucket = settings.s3_bucket
        self.prefix = settings.s3_prefix.strip("/")
        self.client = boto3.client(
            "s3", endpoint_url=settings.s3_endpoint_url, region_name=settings.s3_region,
            aws_access_key_id=settings.s3_access_key_id,
            aws_secret_access_key=secret.get_secret_value() if secret else None,
            config=Config(retries={"max_attempts": 5, "mode": "standard"},
                          s3={"addressing_style": "path"}, max_pool_connections=50))
        if settings.s3_create_bucket:
            self._ensure_bucket()

    def _ensure_bucket(self) -> None:
        from botocore.exceptions import ClientError

        try:
            self.client.head_bucket(Bucket=self.bucket)
        except ClientError:
            try:
                self.client.create_bucket(Bucket=self.bucket)
            except ClientError as e:
                if "BucketAlready" not in str(e):
                    raise

    def _k(self, key: str) -> str:
        check_key(key)
        return f"{self.prefix}/{key}" if self.prefix else key

    def _unk(self, full: str) -> str:
        return full[len(self.prefix) + 1:] if self.prefix else full

    def put_file(self, key: str, path: Path) -> ObjectInfo:
        self.client.upload_file(str(path), self.bucket, self._k(key))  # multipart if large
        info = self.stat(key)
        assert info is not None
        return info

    def put_bytes(self, key: str, data: bytes) -> ObjectInfo:
        r = self.client.put_object(Bucket=self.bucket, Key=self._k(key), Body=data)
        return ObjectInfo(key, len(data), r["ETag"].strip('"'))

    def get_file(self, key: str, path: Path) -> None:
        self.client.download_file(self.bucket, self._k(key), str(path))

    def read_bytes(self, key: str) -> bytes:
        from botocore.exceptions import ClientError

        try:
            return self.client.get_object(Bucket=self.bucket, Key=self._k(key))["Body"].read()
        except ClientError as e:
            if e.response.get("Error", {}).get("Code") in ("NoSuchKey", "404"):
                raise KeyError(key) from e
            raise

    def stat(self, key: str) -> ObjectInfo | None:
        from botocore.exceptions import ClientError

        try:
            r = self.client.head_object(Bucket=self.bucket, Key=self._k(key))
        except ClientError as e:
            if e.response.get("Error", {}).get("Code") in ("404", "NoSuchKey", "NotFound"):
                return None
            raise
        return ObjectInfo(key, int(r["ContentLength"]), r["ETag"].strip('"'))

    def list(self, prefix: str) -> list[ObjectInfo]:
        pfx = self._k(prefix.rstrip("/")) + "/"
        out = []
        for page in self.client.get_paginator("list_objects_v2").paginate(
                Bucket=self.bucket, Prefix=pfx):
            for o in page.get("Contents", []):
                out.append(ObjectInfo(self._unk(o["Key"]), int(o["Size"]),
                                      o["ETag"].strip('"')))
        return sorted(out, key=lambda o: o.key)

    def delete(self, key: str) -> None:
        self.client.delete_object(Bucket=self.bucket, Key=self._k(key))

    def delete_prefix(self, prefix: str) -> None:
        keys = [o.key for o in self.list(prefix)]
        for i in range(0, len(keys), 1000):
            self.client.delete_objects(Bucket=self.bucket, Delete={
                "Objects": [{"Key": self._k(k)} for k in keys[i:i + 1000]], "Quiet": True})

    def move(self, src: str, dst: str) -> None:
        self.copy(src, dst)
        self.delete(src)

    def copy(self, src: str, dst: str) -> None:
        self.client.copy({"Bucket": self.bucket, "Key": self._k(src)}, self.bucket,
                         self._k(dst))  # server side; multipart copy when large

    def iter_range(self, key: str, start: int, end: int, chunk: int = 1 << 20) -> Iterator[bytes]:
        r = self.client.get_object(Bucket=self.bucket, Key=self._k(key),
                                   Range=f"bytes={start}-{end}")
        body = r["Body"]
        try:
            yield from body.iter_chunks(chunk)
        finally:
            body.close()

    def local_dir(self, prefix: str) -> Path | None:
        return None

    def check(self) -> None:
        self.client.head_bucket(Bucket=self.bucket)

    def upload_begin(self, key: str) -> str | None:
        return str(self.client.create_multipart_upload(Bucket=self.bucket,
                                                       Key=self._k(key))["UploadId"])

    def upload_part(self, key: str, upload_id: str | None, part_number: int, offset: int,
                    src: BinaryIO, length: int) -> dict[str, Any]:
        r = self.client.upload_part(Bucket=self.bucket, Key=self._k(key), UploadId=upload_id,
                                    PartNumber=part_number, Body=src, ContentLength=length)
        return {"n": part_number, "offset": offset, "size": length,
                "etag": r["ETag"].strip('"')}

    def upload_finish(self, key: str, upload_id: str | None, parts: list[dict[str, Any]],
                      size: int) -> None:
        self.client.complete_multipart_upload(
            Bucket=self.bucket, Key=self._k(key), UploadId=upload_id,
            MultipartUpload={"Parts": [{"PartNumber": p["n"], "ETag": f'"{p["etag"]}"'}
                                       for p in sorted(parts, key=lambda p: p["n"])]})

    def upload_abort(self, key: str, upload_id: str | None) -> None:
        from botocore.exceptions import ClientError

        if upload_id:
            try:
                self.client.abort_multipart_upload(Bucket=self.bucket, Key=self._k(key),
                                                   UploadId=upload_id)
            except ClientError:
                pass  # already completed or aborted

    def upload_open(self, key: str) -> BinaryIO:
        return self.client.get_object(Bucket=self.bucket, Key=self._k(key))["Body"]


