"""facerig built-in plugins: registered through entry points like any third-party plugin."""
