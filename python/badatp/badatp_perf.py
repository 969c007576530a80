"""BlueSky plugin BADATP_PERF: badatp's BADA 3 performance model (badatp.bluesky).

Copy or symlink this file into BlueSky's plugin directory (<workdir>/plugins), then
``PLUGIN LOAD BADATP_PERF`` (or add 'badatp_perf' to enabled_plugins in settings.cfg): the plugin
selects PERF BADATP. The BADA directory: setting badatp_data_dir, else $BADATP_BLUESKY_DIR, else the
A306 example of the package; ΔT_ISA: setting badatp_isa_dev_K [K].
"""


def init_plugin():
    import badatp.bluesky

    badatp.bluesky.enable()
    config = {
        'plugin_name': 'BADATP_PERF',
        'plugin_type': 'sim',
    }
    return config
