package macs.ofai.learning.esgm.iiop;

import java.io.IOException;
import java.net.Socket;

import javax.net.ssl.SSLSocket;

import org.jacorb.orb.factory.AbstractSocketFactory;

import macs.ofai.learning.modules.management.DeploymentTls;

/**
 * JacORB's SSL client socket factory ({@code jacorb.ssl.socket_factory}) for the deployment's TLS:
 * connects through this JVM's {@linkplain DeploymentTls#installed() installed} TLS, so the ESGM's
 * certificate must be the deployment's and name the host dialled, and this host presents its own.
 * Created by JacORB by name.
 */
public final class TlsSocketFactory extends AbstractSocketFactory {

    private static DeploymentTls tls(String host, int port) throws IOException {
        return DeploymentTls.installed().orElseThrow(() -> new IOException("IIOP over TLS to " + host + ":" + port
                + ": this JVM has no TLS settings"));
    }

    @Override
    public Socket createSocket(String host, int port) throws IOException {
        return tls(host, port).connect(host, port, DeploymentTls.CONNECT_TIMEOUT_MILLIS);
    }

    @Override
    protected Socket doCreateSocket(String host, int port, int timeout) throws IOException {
        return tls(host, port).connect(host, port, timeout > 0 ? timeout : DeploymentTls.CONNECT_TIMEOUT_MILLIS);
    }

    @Override
    public boolean isSSL(Socket socket) {
        return socket instanceof SSLSocket;
    }
}
