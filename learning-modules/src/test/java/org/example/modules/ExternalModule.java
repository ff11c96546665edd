package org.example.modules;

import java.rmi.Remote;

import macs.ofai.tools.ParameterProvider;

/** A module outside the project's packages, for the AdmittedPackages tests. */
public class ExternalModule implements Remote {
    public ExternalModule(ParameterProvider p) {
        p.value("Anything");
    }
}
