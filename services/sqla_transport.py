"""kombu's SQLAlchemy transport, polling every 0.1 s instead of every second.

(kombu passes ``broker_transport_options`` straight to ``create_engine``, so the
polling interval cannot be set there.) The embedded profile's broker.
"""

from __future__ import annotations

from kombu.transport import sqlalchemy as _sqla


class Channel(_sqla.Channel):
    pass


class Transport(_sqla.Transport):
    Channel = Channel
    polling_interval = 0.1
