"""facerig's built-in plugins, registered first and in a fixed order by :mod:`facerig.pluginmanager`.

Each module implements hooks of :mod:`facerig.hookspecs` exactly as a third-party plugin would;
a third-party plugin offering the same name overrides the built-in one (with a warning).
"""
