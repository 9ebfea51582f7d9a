# pvbatch tests of the plugin
