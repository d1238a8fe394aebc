# Firmware package manifest (micropython-lib style), for freezing or `mpremote mip`.
metadata(
    description="magloc firmware: MLX90393 array over TCA9548A muxes, cycle-aligned scan, framed msgpack stream.",
    version="0.1.0",
    license="MIT",
)
module("compat.py", opt=3)
module("crc.py", opt=3)
module("crc_viper.py", opt=3)  # native code: built for the port's own -march
module("wire.py", opt=3)
module("mlx90393.py", opt=3)
module("tca9548a.py", opt=3)
module("passes.py", opt=3)
module("scan_viper.py", opt=3)  # native code
module("rp2i2c.py", opt=3)  # native code, rp2 only
module("scanner.py", opt=3)
module("busclear.py", opt=3)
module("config.py", opt=3)
module("port.py", opt=3)
module("app.py", opt=3)
module("main.py", opt=3)
module("boot.py", opt=3)
