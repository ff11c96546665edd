package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.io.Serializable;
import java.net.Socket;
import java.rmi.server.RMIClientSocketFactory;

/**
 * The client side of RMI over the deployment's TLS: it travels inside every stub a TLS endpoint
 * exports, and in the JVM that calls the stub connects through that JVM's own {@linkplain
 * DeploymentTls#installed() installed} TLS (its key, its trust in the deployment's CA). It carries
 * no key material itself. A JVM that has no TLS installed cannot call such a stub: the call fails
 * with an IOException that says so.
 *
 * @param timeoutMillis how long the connect may take (the handshake is bounded by {@link
 *                      DeploymentTls#HANDSHAKE_TIMEOUT_MILLIS}); 0 means {@link
 *                      DeploymentTls#CONNECT_TIMEOUT_MILLIS}. After the handshake reads have no
 *                      time limit of their own (RMI sets what it needs).
 */
public record TlsRmiClientSocketFactory(int timeoutMillis) implements RMIClientSocketFactory, Serializable {

    /** The factory of exported stubs (the default connect timeout). */
    public TlsRmiClientSocketFactory() {
        this(0);
    }

    @Override
    public Socket createSocket(String host, int port) throws IOException {
        DeploymentTls tls = DeploymentTls.installed().orElseThrow(() -> new IOException("//" + host + ":" + port
                + " speaks TLS, and this JVM has no TLS settings (give its config " + String.join(", ",
                        macs.ofai.tools.ModuleParameters.TLS) + ", or a command its --tls host folder)"));
        return tls.connect(host, port, timeoutMillis > 0 ? timeoutMillis : DeploymentTls.CONNECT_TIMEOUT_MILLIS);
    }
}
